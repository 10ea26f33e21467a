// Sheet extraction: the inverse of the pillow and of the atomic pillow (isomorphic to the mesh before),
// a grid layer, random pillows undone by extraction, refusals (all-or-nothing), labels.
#include "hexdual/ops/extract_sheet.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/pillow.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;
using test::topology_errors;

// The new sheet's edges: each pillow hex (after the re-created hexes in created_hexes) joins corner c of
// its face in F to corner c + 4, its copy (pillow.h). For an atomic pillow the same holds of both hexes.
std::vector<EdgeHandle> sheet_edges_of_pillow(const HexMesh& mesh, const TopologyChange& change) {
  const HexTopology& t = mesh.topology();
  std::vector<EdgeHandle> edges;
  for (std::size_t i = change.replaced_hexes.size(); i < change.created_hexes.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      const auto corners = t.hex_vertices(change.created_hexes[i]);
      edges.push_back(t.find_edge(corners[c], corners[c + 4]));
    }
  return edges;
}

TEST(ExtractSheet, UndoesThePillowOfAHexInsideAGrid) {
  const HexMesh before = make_grid({.nx = 3, .ny = 3, .nz = 3});
  HexMesh mesh = before;
  const HexHandle centre[] = {HexHandle(13)};
  const TopologyChange made = pillow(mesh, centre);
  const std::size_t sheets = HexDual::build(mesh.topology()).num_sheets();
  const TopologyChange change = extract_sheet(mesh, sheet_edges_of_pillow(mesh, made).front());
  EXPECT_EQ(counts(mesh), counts(before));
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), sheets - 1);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, before, 1e-9).has_value());
  EXPECT_EQ(change.deleted_hexes.size() - change.created_hexes.size(), 6u);  // the 6 pillow hexes
  EXPECT_TRUE(topology_errors(mesh).empty());
}

TEST(ExtractSheet, UndoesAnAtomicPillowOnTheBoundaryAndInside) {
  // The atomic pillow's sheet is the sphere of its two hexes: extracting it is AP^-1.
  for (const bool boundary : {true, false}) {
    const HexMesh before = make_grid({.nx = 1, .ny = 1, .nz = boundary ? 1 : 2});
    HexMesh mesh = before;
    const QuadHandle q = boundary ? mesh.topology().boundary_quads().front() : test::quad_between(mesh, HexHandle(0), HexHandle(1));
    const TopologyChange made = atomic_pillow(mesh, q);
    (void)extract_sheet(mesh, sheet_edges_of_pillow(mesh, made).front());
    EXPECT_EQ(counts(mesh), counts(before));
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, before, 1e-9).has_value()) << (boundary ? "boundary" : "inside");
  }
}

TEST(ExtractSheet, RefusesASheetThatCrossesItself) {
  auto [mesh, edge] = test::self_intersecting_sheet();
  const HexDual dual = HexDual::build(mesh.topology());
  ASSERT_TRUE(dual.sheet(dual.sheet_of(edge)).self_intersecting);
  const std::string before = fingerprint(mesh);
  try {
    (void)extract_sheet(mesh, edge);
    ADD_FAILURE() << "extracted";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "sheet-not-self-intersecting");
  }
  EXPECT_EQ(fingerprint(mesh), before);
}

TEST(ExtractSheet, RemovesALayerOfAGrid) {
  // The sheet of a vertical edge of a 3x3x4 grid is a horizontal layer: without it, a 3x3x3 grid. Its
  // vertices merge at their midpoints, so the hexes stay valid, and the side vertices stay on the sides.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 4});
  const auto e = mesh.topology().find_edge(VertexHandle(16), VertexHandle(32));  // (0,0,1)-(0,0,2)
  ASSERT_TRUE(e.is_valid());
  const TopologyChange change = extract_sheet(mesh, e);
  const HexMesh three = make_grid({.nx = 3, .ny = 3, .nz = 3});
  EXPECT_EQ(counts(mesh), counts(three));
  EXPECT_TRUE(find_isomorphism(mesh.topology(), three.topology()).has_value());
  EXPECT_EQ(change.deleted_vertices.size(), 16u);
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
  // Levels z = 1 and z = 2 (16 vertices each) merge at their midpoints: 16 vertices at each of 0, 1.5, 3, 4.
  std::map<double, int> at_height;
  for (VertexHandle v : mesh.topology().vertices()) ++at_height[mesh.position(v).z()];
  EXPECT_EQ(at_height, (std::map<double, int>{{0.0, 16}, {1.5, 16}, {3.0, 16}, {4.0, 16}}));
}

TEST(ExtractSheet, UndoesRandomPillowsOnAGrid) {
  // Pillow a random connected set, extract every sheet it made: the mesh is the one before, up to
  // isomorphism (where the sheet ended on the boundary, merged vertices on it may move along it).
  std::mt19937_64 rng(5);
  int undone = 0;
  for (int round = 0; round < 40; ++round) {
    const HexMesh before = make_grid({.nx = 4, .ny = 4, .nz = 3});
    HexMesh mesh = before;
    std::vector<HexHandle> set{HexHandle(static_cast<std::uint32_t>(rng() % 48))};
    for (int grow = 0; grow < 5; ++grow) {
      const HexHandle from = set[rng() % set.size()];
      const HexHandle next = mesh.topology().other_hex(mesh.topology().hex_quads(from)[rng() % 6], from);
      if (next.is_valid() && std::find(set.begin(), set.end(), next) == set.end()) set.push_back(next);
    }
    TopologyChange made;
    try {
      made = pillow(mesh, set, rng() % 2 ? PillowSurface::with_boundary : PillowSurface::toward_other_hexes);
    } catch (const OperationError&) {
      continue;
    }
    for (EdgeHandle e : sheet_edges_of_pillow(mesh, made))
      if (mesh.topology().is_alive(e)) (void)extract_sheet(mesh, e);
    ASSERT_TRUE(topology_errors(mesh).empty()) << "round " << round;
    EXPECT_EQ(counts(mesh), counts(before)) << "round " << round;
    EXPECT_TRUE(find_isomorphism(mesh.topology(), before.topology()).has_value()) << "round " << round;
    ++undone;
  }
  EXPECT_GT(undone, 20);
}

TEST(ExtractSheet, KeepsTheBoundaryLabelsOfABoundaryPillow) {
  const HexMesh before = make_grid({.nx = 3, .ny = 3, .nz = 3, .label_sides = true});
  HexMesh mesh = before;
  std::vector<HexHandle> all(mesh.topology().hexes().begin(), mesh.topology().hexes().end());
  const TopologyChange made = pillow(mesh, all, PillowSurface::with_boundary);
  const TopologyChange change = extract_sheet(mesh, sheet_edges_of_pillow(mesh, made).front());
  EXPECT_TRUE(change.lost_quad_labels.empty());
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, before, 1e-9).has_value());
  for (QuadHandle q : mesh.topology().boundary_quads())
    EXPECT_EQ(mesh.quad_label(q), test::grid_side_label(mesh.centroid(q), 3.0)) << "quad " << q.index();
}

TEST(ExtractSheet, OfAnOuterLayerKeepsTheBoundaryAndItsNodeSets) {
  // The layer 0 < x < 1 of a 4x4x4 grid: its vertices at x = 0 (a face, or a rim of the box) outrank those
  // at x = 1, so the box keeps its shape and the vertices at x = 0 their label (a node set).
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 4});
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v).x() == 0.0) mesh.set_vertex_label(v, 9);
  (void)extract_sheet(mesh, mesh.topology().find_edge(VertexHandle(0), VertexHandle(1)));  // (0,0,0)-(1,0,0)
  EXPECT_TRUE(find_isomorphism(mesh.topology(), make_grid({.nx = 3, .ny = 4, .nz = 4}).topology()).has_value());
  std::size_t labelled = 0;
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);
    EXPECT_TRUE(p.x() == 0.0 || p.x() >= 2.0) << p.transpose();
    labelled += mesh.vertex_label(v) == 9;
    if (p.x() == 0.0) EXPECT_EQ(mesh.vertex_label(v), 9);
  }
  EXPECT_EQ(labelled, 25u);
  for (QuadHandle q : mesh.topology().boundary_quads())
    for (VertexHandle v : mesh.topology().quad_vertices(q)) {
      const Vec3 p = mesh.position(v);
      EXPECT_TRUE(std::min({p.x(), p.y(), p.z()}) == 0.0 || std::max({p.x(), p.y(), p.z()}) == 4.0) << p.transpose();
    }
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
}

TEST(ExtractSheet, EveryExtractionAfterAPillowIsRefusedOrACellComplex) {
  // A 3x3x3 grid pillowed at a corner, an edge, a face and the centre hex, then every edge's sheet tried.
  // Some would make two hexes meet in more than one cell (the pillow hexes on opposite faces of a boundary
  // hex, pressed together): those are refused, with the mesh unchanged, as check_extract_sheet says.
  int refused_as_not_manifold = 0, extracted = 0;
  for (const std::uint32_t hex : {0u, 1u, 4u, 13u}) {
    HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
    const HexHandle set[] = {HexHandle(hex)};
    (void)pillow(mesh, set);
    const std::vector<EdgeHandle> edges(mesh.topology().edges().begin(), mesh.topology().edges().end());
    for (EdgeHandle e : edges) {
      HexMesh trial = mesh;
      std::string checked;
      try {
        check_extract_sheet(trial, e);
      } catch (const OperationError& error) {
        checked = error.precondition();
      }
      const std::string before = fingerprint(trial);
      try {
        (void)extract_sheet(trial, e);
        EXPECT_EQ(checked, "") << "hex " << hex << ", edge " << e.index();
      } catch (const OperationError& error) {
        EXPECT_EQ(error.precondition(), checked);
        EXPECT_EQ(fingerprint(trial), before);
        refused_as_not_manifold += error.precondition() == "result-manifold";
        continue;
      }
      ++extracted;
      const std::vector<std::string> errors = topology_errors(trial);
      ASSERT_TRUE(errors.empty()) << "hex " << hex << ", edge " << e.index() << ": " << errors.front();
    }
  }
  EXPECT_GT(refused_as_not_manifold, 0);
  EXPECT_GT(extracted, 400);
}

TEST(ExtractSheet, TwoEdgesOfOneSheetNamedByOnePointAreOnePlace) {
  // Spacing 2 along z: the point (0.5, 0, 3) is as near the edges (0,0,2)-(0,0,4) and (1,0,2)-(1,0,4),
  // both of the sheet of the top layer 2 < z < 4, which extract-sheet removes either way.
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2, .spacing = {1.0, 1.0, 2.0}});
  EXPECT_EQ(select_entities(mesh, parse_selector("edge@0.5,0,3")).size(), 2u);
  const TopologyChange change = apply_operation(mesh, parse_operation("extract-sheet edge@0.5,0,3"));
  EXPECT_EQ(change.deleted_hexes.size() - change.created_hexes.size(), 4u);
}

TEST(ExtractSheet, OfASheetEndingOnTheBoundaryLosesNoLabel) {
  // A block on the bottom of a labelled grid pillowed toward the rest: its sheet ends on the bottom, where
  // its side quads took the bottom's label. They shrink to edges when the sheet goes, and the label stays
  // with the bottom's other faces: nothing is lost, and every side keeps its label and its count.
  const HexMesh before = make_grid({.nx = 4, .ny = 4, .nz = 3, .label_sides = true});
  HexMesh mesh = before;
  std::vector<HexHandle> block;
  for (HexHandle h : mesh.topology().hexes()) {
    const Vec3 c = mesh.centroid(h);
    if (c.x() > 1 && c.x() < 3 && c.y() > 1 && c.y() < 3 && c.z() < 2) block.push_back(h);
  }
  const TopologyChange made = pillow(mesh, block);
  const TopologyChange change = extract_sheet(mesh, sheet_edges_of_pillow(mesh, made).front());
  EXPECT_TRUE(change.lost_quad_labels.empty());
  std::map<int, int> labels, labels_before;
  for (QuadHandle q : mesh.topology().boundary_quads()) ++labels[mesh.quad_label(q)];
  for (QuadHandle q : before.topology().boundary_quads()) ++labels_before[before.quad_label(q)];
  EXPECT_EQ(labels, labels_before);
}

TEST(ExtractSheet, RefusesWhatItCannotDoAndChangesNothing) {
  const auto refused = [](HexMesh& mesh, EdgeHandle e) {
    const std::string before = fingerprint(mesh);
    std::string precondition;
    try {
      check_extract_sheet(mesh, e);
    } catch (const OperationError& error) {
      precondition = error.precondition();
    }
    try {
      (void)extract_sheet(mesh, e);
      ADD_FAILURE() << "extract_sheet went through where check_extract_sheet refused " << precondition;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), precondition);
    }
    EXPECT_EQ(fingerprint(mesh), before);
    return precondition;
  };
  HexMesh cube = make_grid({});
  EXPECT_EQ(refused(cube, EdgeHandle(99)), "edge-exists");
  // Every sheet of a one-hex-thick slab is all of it: the merged caps would be on no hex.
  EXPECT_EQ(refused(cube, EdgeHandle(0)), "sheet-leaves-entities");
  HexMesh slab = make_grid({.nx = 3, .ny = 3, .nz = 1});
  EXPECT_EQ(refused(slab, slab.topology().find_edge(VertexHandle(0), VertexHandle(16))), "sheet-leaves-entities");
  EXPECT_THROW((void)parse_operation("extract-sheet quad:1"), std::invalid_argument);
}

}  // namespace
}  // namespace hexdual
