// Uniform refinement: a grid refined is the finer grid (topology and positions, built independently); in
// any state the result is the one dicing every sheet in turn gives (ops/dice_sheet.h, an independent
// construction); each hex of a jittered grid and of a state that is not a cell complex into parts^3, labels,
// the net change, undo and redo, a failure half-way, the dual after it, refusals; as a script line, and
// inside a larger run (labels carried as by separate runs).
#include "hexdual/ops/refine_uniformly.h"

#include <gtest/gtest.h>

#include <set>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hexdual/dual/dual_update.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/dice_sheet.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/isomorphism.h"
#include "hexdual/topology/sheet_edges.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;

// The refinement as dicing each sheet of the original in turn: one edge of each, taken before the first
// dicing (dicing one sheet keeps every other sheet's edges).
HexMesh refined_by_dicing(HexMesh mesh, int parts) {
  const HexTopology& t = mesh.topology();
  std::vector<char> seen(t.edge_capacity(), 0);
  std::vector<EdgeHandle> one_per_sheet;
  for (EdgeHandle e : t.edges()) {
    if (seen[e.index()]) continue;
    one_per_sheet.push_back(e);
    for (EdgeHandle member : sheet_edges(t, e)) seen[member.index()] = 1;
  }
  for (EdgeHandle e : one_per_sheet) (void)dice_sheet(mesh, e, parts);
  return mesh;
}

// The same mesh up to numbering: isomorphic with the boundary fixed, every vertex at the same place with the
// same label, every quad and hex with the same label.
void expect_same_mesh(const HexMesh& a, const HexMesh& b) {
  ASSERT_EQ(counts(a), counts(b));
  const auto map = find_isomorphism_fixing_boundary(a, b, 1e-9);
  ASSERT_TRUE(map.has_value());
  for (VertexHandle v : a.topology().vertices()) {
    EXPECT_LT((a.position(v) - b.position((*map)(v))).norm(), 1e-9) << v.index();
    EXPECT_EQ(a.vertex_label(v), b.vertex_label((*map)(v))) << v.index();
  }
  for (QuadHandle q : a.topology().quads()) EXPECT_EQ(a.quad_label(q), b.quad_label((*map)(q))) << q.index();
  for (HexHandle h : a.topology().hexes()) EXPECT_EQ(a.hex_label(h), b.hex_label((*map)(h))) << h.index();
}

// A jittered grid with labels on its sides' quads and vertices and on its hexes, then an atomic pillow
// (two hexes sharing 5 quads).
HexMesh labelled_pillow_state() {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.15, .seed = 4, .label_sides = true});
  for (HexHandle h : mesh.topology().hexes()) mesh.set_hex_label(h, 1 + static_cast<int>(h.index() % 3));
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v).x() < 0.2) mesh.set_vertex_label(v, 7);  // a node set on the x = 0 side
  (void)atomic_pillow(mesh, test::quad_between(mesh, HexHandle(0), HexHandle(1)));
  return mesh;
}

TEST(RefineUniformly, AGridRefinedIsTheFinerGrid) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 3, .nz = 1, .spacing = {1.0, 2.0, 3.0}});
  const TopologyChange change = refine_uniformly(mesh, 3);
  const HexMesh finer = make_grid({.nx = 6, .ny = 9, .nz = 3, .spacing = {1.0 / 3, 2.0 / 3, 1.0}});
  EXPECT_EQ(counts(mesh), counts(finer));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, finer, 1e-12).has_value());
  // The net change: every original hex, quad and edge went (each was cut), the 3 x 4 x 2 = 24 original
  // vertices stayed; what was made is what there is now beyond them.
  EXPECT_EQ(change.deleted_hexes.size(), 6u);
  EXPECT_EQ(change.created_hexes.size(), 6u * 27);
  EXPECT_EQ(change.replaced_hexes.size(), 6u);
  EXPECT_TRUE(change.deleted_vertices.empty());
  EXPECT_EQ(change.created_vertices.size(), mesh.topology().num_vertices() - 3u * 4 * 2);
  EXPECT_EQ(change.created_quads.size(), mesh.topology().num_quads());
  // Each original hex (i, j) of the 2 x 3 grid, handle i + 2 j, is paired with a piece inside its box
  // [i, i + 1] x [2 j, 2 j + 2] x [0, 3] (the handles are the new mesh's: an original's number may be
  // another piece's now).
  std::set<std::uint32_t> originals, pieces;
  for (const auto& [original, piece] : change.replaced_hexes) {
    originals.insert(original.index());
    pieces.insert(piece.index());
    ASSERT_TRUE(mesh.topology().is_alive(piece));
    const double i = original.index() % 2, j = original.index() / 2;
    const Vec3 c = mesh.centroid(piece);
    EXPECT_TRUE(c.x() > i && c.x() < i + 1 && c.y() > 2 * j && c.y() < 2 * j + 2 && c.z() > 0 && c.z() < 3)
        << "hex " << original.index() << " paired with a piece at " << c.transpose();
  }
  EXPECT_EQ(originals, (std::set<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(pieces.size(), 6u);
}

TEST(RefineUniformly, EveryHexBecomesPartsCubedInAnyState) {
  // A jittered labelled grid, then an atomic pillow (two hexes sharing 5 quads): each hex of it into 8.
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.15, .seed = 4, .label_sides = true});
  for (HexHandle h : mesh.topology().hexes()) mesh.set_hex_label(h, 1 + static_cast<int>(h.index() % 3));
  (void)atomic_pillow(mesh, test::quad_between(mesh, HexHandle(0), HexHandle(1)));
  std::map<int, std::size_t> labels;
  for (HexHandle h : mesh.topology().hexes()) ++labels[mesh.hex_label(h)];
  const std::size_t hexes = mesh.topology().num_hexes();
  const std::size_t sheets = HexDual::build(mesh.topology()).num_sheets();
  const TopologyChange change = refine_uniformly(mesh, 2);
  EXPECT_EQ(mesh.topology().num_hexes(), 8 * hexes);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), 2 * sheets);
  std::map<int, std::size_t> after;
  for (HexHandle h : mesh.topology().hexes()) ++after[mesh.hex_label(h)];
  for (auto& [label, count] : labels) count *= 8;
  EXPECT_EQ(after, labels);
  EXPECT_TRUE(change.lost_quad_labels.empty());
  for (QuadHandle q : mesh.topology().boundary_quads()) EXPECT_NE(mesh.quad_label(q), 0);
}

TEST(RefineUniformly, EqualsDicingEverySheetInAnyState) {
  // A pillow state with labels, a sheet crossing itself (its crossing hexes are cut twice by one sheet),
  // and a ring whose sheet is one-sided.
  std::vector<HexMesh> states{labelled_pillow_state(), test::self_intersecting_sheet().first, test::half_twisted_ring(12)};
  for (const HexMesh& state : states)
    for (const int parts : {2, 3}) {
      HexMesh mesh = state;
      (void)refine_uniformly(mesh, parts);
      EXPECT_EQ(mesh.topology().num_hexes(), static_cast<std::size_t>(parts * parts * parts) * state.topology().num_hexes());
      EXPECT_TRUE(test::broken_incidences(mesh).empty());
      expect_same_mesh(mesh, refined_by_dicing(state, parts));
    }
}

TEST(RefineUniformly, TheNodeSetOfASideGainsTheSidesNewVerticesOnly) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v).x() == 0) mesh.set_vertex_label(v, 5);
  (void)refine_uniformly(mesh, 3);
  // Hand count: the x = 0 side of the 6x6x6 grid has 7 x 7 vertices; no other vertex is in the set.
  std::size_t in_set = 0;
  for (VertexHandle v : mesh.topology().vertices()) {
    const bool on_side = std::abs(mesh.position(v).x()) < 1e-12;
    EXPECT_EQ(mesh.vertex_label(v), on_side ? 5 : 0);
    in_set += mesh.vertex_label(v) == 5 ? 1 : 0;
  }
  EXPECT_EQ(in_set, 49u);
}

TEST(RefineUniformly, UndoAndRedoThroughTheJournalAreExact) {
  HexMesh mesh = labelled_pillow_state();
  const std::string before = fingerprint(mesh);
  Journal journal;
  (void)journal.apply(mesh, "refine", [&] { return refine_uniformly(mesh, 2); });
  const std::string after = fingerprint(mesh);
  journal.undo(mesh);
  EXPECT_EQ(fingerprint(mesh), before);
  journal.redo(mesh);
  EXPECT_EQ(fingerprint(mesh), after);
  journal.undo(mesh);
  EXPECT_EQ(fingerprint(mesh), before);
  // An edit after the undo drops the refinement, and works on the original's handles.
  (void)journal.apply(mesh, "pillow", [&] { return atomic_pillow(mesh, test::quad_between(mesh, HexHandle(2), HexHandle(5))); });
  EXPECT_FALSE(journal.can_redo());
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
}

TEST(RefineUniformly, AFailureHalfWayChangesNothing) {
  HexMesh mesh = labelled_pillow_state();
  EditLog outer;  // as a journal's: a failed run must leave nothing in it
  mesh.set_edit_log(&outer);
  const std::string before = fingerprint(mesh);
  const auto capacities = mesh.topology().capacities();
  const auto stop_half_way = [](double done) {
    if (done > 0.5) throw std::runtime_error("stop");
  };
  EXPECT_THROW((void)refine_uniformly(mesh, 2, stop_half_way), std::runtime_error);
  EXPECT_EQ(fingerprint(mesh), before);
  EXPECT_EQ(mesh.topology().capacities(), capacities);
  EXPECT_TRUE(outer.empty());
  mesh.set_edit_log(nullptr);
}

TEST(RefineUniformly, TheDualAfterItIsTheDualOfTheResult) {
  HexMesh mesh = labelled_pillow_state();
  HexDual dual = HexDual::build(mesh.topology());
  const std::size_t sheets = dual.num_sheets();
  EditLog log;
  mesh.set_edit_log(&log);
  (void)refine_uniformly(mesh, 3);
  mesh.set_edit_log(nullptr);
  EXPECT_TRUE(log.replaces_mesh());
  EXPECT_THROW((void)change_from_edit_log(log), std::invalid_argument);
  (void)update_dual(dual, mesh.topology(), log);
  EXPECT_EQ(dual.num_sheets(), 3 * sheets);
  EXPECT_EQ(dual.num_sheets(), HexDual::build(mesh.topology()).num_sheets());
  EXPECT_EQ(dual.num_chords(), HexDual::build(mesh.topology()).num_chords());
}

TEST(RefineUniformly, CurvedBoundaryFollowsTheSurfaceTheBoundaryApproximates) {
  const HexMesh coarse = test::annulus(16);
  for (const int parts : {2, 3}) {
    HexMesh straight = coarse;
    HexMesh curved = coarse;
    (void)refine_uniformly(straight, parts);
    (void)refine_uniformly(curved, parts, {}, {.curved_boundary = true});
    EXPECT_EQ(counts(curved), counts(straight));
    // Straight edges cut the cylinders' chords: about R (1 - cos(pi / 16)) = 0.029 off the outer one.
    EXPECT_GT(test::off_the_cylinders(straight), 0.02);
    EXPECT_LT(test::off_the_cylinders(curved), 1e-3) << parts;
    // The flat caps stay flat, and the radial and vertical edges straight: every vertex is on a cap, or on
    // one of the K + 1 heights.
    for (VertexHandle v : curved.topology().vertices()) {
      const double z = curved.position(v).z() * 2 * parts;
      EXPECT_NEAR(z, std::round(z), 1e-9);
    }
    EXPECT_EQ(summarize_scaled_jacobian(curved).num_inverted, 0u);
    EXPECT_GE(summarize_scaled_jacobian(curved).min_scaled_jacobian, summarize_scaled_jacobian(straight).min_scaled_jacobian - 1e-9);
  }
}

TEST(RefineUniformly, CurvedBoundaryKeepsAThinLayerAtAConcaveWallValid) {
  // A layer 0.01 thick on the inner cylinder: the inner wall's curves bulge 1 - cos(pi / 16) = 0.019 into
  // the ring, through the layer, so its pieces go back towards the straight places until none is inverted;
  // the outer cylinder, far from that, is still followed.
  const HexMesh coarse = test::annulus(16, {1.0, 1.01, 1.5});
  for (const int parts : {2, 3}) {
    HexMesh curved = coarse;
    (void)refine_uniformly(curved, parts, {}, {.curved_boundary = true});
    EXPECT_EQ(summarize_scaled_jacobian(curved).num_inverted, 0u) << parts;
    double outer = 0.0;
    for (VertexHandle v : curved.topology().vertices()) {
      const Vec3 p = curved.position(v);
      const double r = std::hypot(p.x(), p.y());
      if (std::abs(r - 1.5) < 0.1) outer = std::max(outer, std::abs(r - 1.5));
    }
    EXPECT_LT(outer, 1e-3) << parts;
  }
}

TEST(RefineUniformly, CurvedBoundaryLeavesAFlatBoundaryAsItIs) {
  // A box: its faces are flat and its creases straight, so curves through them are the straight edges.
  const HexMesh box = make_grid({.nx = 3, .ny = 2, .nz = 2, .spacing = {1.0, 0.5, 2.0}});
  HexMesh straight = box;
  HexMesh curved = box;
  (void)refine_uniformly(straight, 3);
  (void)refine_uniformly(curved, 3, {}, {.curved_boundary = true});
  for (VertexHandle v : straight.topology().vertices())
    EXPECT_LT((straight.position(v) - curved.position(v)).norm(), 1e-12) << v.index();
}

TEST(RefineUniformly, JitteredHexesStayValid) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.15, .seed = 8});
  (void)refine_uniformly(mesh, 3);
  EXPECT_EQ(mesh.topology().num_hexes(), 27u * 27);
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
  EXPECT_TRUE(test::topology_errors(mesh).empty());
}

TEST(RefineUniformly, RefusalsChangeNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const std::string before = fingerprint(mesh);
  for (const int parts : {1, 0, -2, max_refine_parts + 1}) {
    try {
      (void)refine_uniformly(mesh, parts);
      ADD_FAILURE() << parts;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "parts-in-range");
    }
  }
  for (const double angle : {0.0, -5.0, 180.0, std::nan("")}) {
    try {
      (void)refine_uniformly(mesh, 2, {}, {.curved_boundary = true, .feature_angle_degrees = angle});
      ADD_FAILURE() << angle;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "feature-angle-in-range");
    }
  }
  HexMesh copy = mesh;  // not curved: the angle is not used
  EXPECT_NO_THROW((void)refine_uniformly(copy, 2, {}, {.feature_angle_degrees = 0.0}));
  EXPECT_EQ(fingerprint(mesh), before);
}

TEST(RefineUniformly, RefusesAHexWhoseFacesHoldDifferentEdgesOnOnePairOfCorners) {
  auto [mesh, edge] = test::hex_with_two_edges_on_one_side();
  const std::string before = fingerprint(mesh);
  try {
    (void)refine_uniformly(mesh, 2);
    ADD_FAILURE() << "refined";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "hex-faces-share-edges");
  }
  EXPECT_EQ(fingerprint(mesh), before);
}

TEST(RefineUniformly, AsAScriptLine) {
  const OperationCall plain = parse_operation("refine 2");
  EXPECT_EQ(plain.name, "refine");
  EXPECT_EQ(plain.parts, 2);
  EXPECT_FALSE(plain.curved);
  const OperationCall curved = parse_operation("refine +3 curved=45");
  EXPECT_EQ(curved.parts, 3);
  EXPECT_TRUE(curved.curved);
  EXPECT_EQ(curved.feature_angle, 45.0);
  EXPECT_FALSE(parse_operation("refine 2 curved").feature_angle.has_value());
  for (const char* bad : {"refine", "refine 2 3", "refine two", "refine 2.5", "refine 2 flat", "refine 2 curved=x",
                          "refine 2 curved curved", "refine edge:1"})
    EXPECT_THROW((void)parse_operation(bad), std::invalid_argument) << bad;
  try {
    (void)parse_operation("refine 2 curved=45 curved");
    ADD_FAILURE();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("curved is given twice"), std::string::npos) << error.what();
  }
  const auto names = operation_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "refine"), names.end());

  // The line does what the function does, and its resolved text is the line as the history writes it.
  const HexMesh original = labelled_pillow_state();
  for (const auto& [line, options] : {std::pair{"refine +2", RefineOptions{}},
                                      std::pair{"refine 2 curved=45", RefineOptions{.curved_boundary = true, .feature_angle_degrees = 45}}}) {
    HexMesh by_line = original;
    HexMesh by_function = original;
    EXPECT_EQ(resolve_operation(by_line, parse_operation(line)).text,
              options.curved_boundary ? "refine 2 curved=45" : "refine 2");
    const TopologyChange change = apply_operation(by_line, parse_operation(line));
    const TopologyChange expected = refine_uniformly(by_function, 2, {}, options);
    EXPECT_EQ(fingerprint(by_line), fingerprint(by_function)) << line;
    EXPECT_EQ(change.created_hexes, expected.created_hexes);
    EXPECT_EQ(change.replaced_hexes, expected.replaced_hexes);
  }
  // Refused as the function refuses, with nothing changed.
  HexMesh mesh = original;
  for (const auto& [line, precondition] : {std::pair{"refine 11", "parts-in-range"}, std::pair{"refine 1", "parts-in-range"},
                                           std::pair{"refine 2 curved=180", "feature-angle-in-range"}}) {
    try {
      (void)apply_operation(mesh, parse_operation(line));
      ADD_FAILURE() << line;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), precondition) << line;
    }
    EXPECT_EQ(fingerprint(mesh), fingerprint(original)) << line;
  }
  OperationCall without_count;
  without_count.name = "refine";
  EXPECT_THROW((void)apply_operation(mesh, without_count), OperationError);
  EXPECT_EQ(fingerprint(mesh), fingerprint(original));
}

// A labelled grid whose x = 0 side is labelled 1 (label_sides) and one interior quad 4 (an internal surface),
// with the quad at the middle of the x = 0 side and that interior quad.
struct LabelledEdits {
  HexMesh mesh;
  QuadHandle side;
  QuadHandle internal;
};

LabelledEdits labelled_edits() {
  LabelledEdits s{make_grid({.nx = 3, .ny = 2, .nz = 2, .label_sides = true}), {}, {}};
  for (QuadHandle q : s.mesh.topology().quads()) {
    const Vec3 c = s.mesh.centroid(q);
    if (c.isApprox(Vec3(0.0, 0.5, 0.5))) s.side = q;
    if (c.isApprox(Vec3(2.0, 1.5, 1.5))) s.internal = q;
  }
  s.mesh.set_quad_label(s.internal, 4);
  return s;
}

TEST(RefineUniformly, InsideALargerRunCarriesTheLabelsOfTheEditsBeforeItAsSeparateRunsWould) {
  // Separate runs: the atomic pillow's new boundary quad takes the side's label at the end of its run, and
  // the face shrink's internal surface is lost (counted once); then the refinement copies the labels.
  LabelledEdits separate = labelled_edits();
  (void)atomic_pillow(separate.mesh, separate.side);
  const TopologyChange shrink = face_shrink(separate.mesh, separate.internal);
  ASSERT_EQ(shrink.lost_quad_labels, std::vector<int>{4});
  (void)refine_uniformly(separate.mesh, 2);

  // One run: the same mesh, and the same label counted as lost. Called directly, and as a script runs them
  // (each call a run of its own nested in the script's, the refinement's run nested in the call's).
  for (const bool by_call : {false, true}) {
    LabelledEdits together = labelled_edits();
    const TopologyChange change = all_or_nothing(together.mesh, [&] {
      if (!by_call) {
        (void)atomic_pillow(together.mesh, together.side);
        (void)face_shrink(together.mesh, together.internal);
        return refine_uniformly(together.mesh, 2);
      }
      (void)apply_operation(together.mesh, parse_operation("ap quad:" + std::to_string(together.side.index())));
      (void)apply_operation(together.mesh, parse_operation("fs quad:" + std::to_string(together.internal.index())));
      return apply_operation(together.mesh, parse_operation("refine 2"));
    });
    EXPECT_EQ(fingerprint(together.mesh), fingerprint(separate.mesh)) << by_call;
    EXPECT_EQ(change.lost_quad_labels, std::vector<int>{4}) << by_call;
    // Every boundary piece has a side's label: the pieces of the pillow's new boundary quad too.
    for (QuadHandle q : together.mesh.topology().boundary_quads())
      EXPECT_NE(together.mesh.quad_label(q), 0) << q.index() << " " << by_call;
  }
}

}  // namespace
}  // namespace hexdual
