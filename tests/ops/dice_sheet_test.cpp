// Sheet dicing: a grid layer diced is the longer grid (topology and positions), the counts by hand from the
// sheet's size, the dual, states that are not cell complexes (an atomic pillow), extraction as its inverse,
// labels, refusals (all-or-nothing), the journal, and calls by name.
#include "hexdual/ops/dice_sheet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/extract_sheet.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/isomorphism.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;
using test::topology_errors;

// Vertex (i, j, k) of make_grid's nx x ny x nz grid.
VertexHandle grid_vertex(const GridOptions& g, int i, int j, int k) {
  return VertexHandle(static_cast<std::uint32_t>(i + (g.nx + 1) * (j + (g.ny + 1) * k)));
}

// The edge of the grid from vertex (i, j, k) one step along `axis`.
EdgeHandle grid_edge(const HexMesh& mesh, const GridOptions& g, int i, int j, int k, int axis) {
  std::array<int, 3> to{i, j, k};
  ++to[axis];
  const EdgeHandle e = mesh.topology().find_edge(grid_vertex(g, i, j, k), grid_vertex(g, to[0], to[1], to[2]));
  EXPECT_TRUE(e.is_valid());
  return e;
}

TEST(DiceSheet, ALayerOfAGridDicedIsTheLongerGrid) {
  // The sheet of the x-edges in 1 < x < 2 of a 3x3x3 grid is that layer; diced into 3 it is a 5x3x3 grid
  // whose x-planes are at 0, 1, 4/3, 5/3, 2, 3: built so independently and compared with the boundary fixed.
  const GridOptions g{.nx = 3, .ny = 3, .nz = 3};
  HexMesh mesh = make_grid(g);
  const std::size_t sheets = HexDual::build(mesh.topology()).num_sheets();
  const TopologyChange change = dice_sheet(mesh, grid_edge(mesh, g, 1, 2, 0, 0), 3);
  HexMesh expected = make_grid({.nx = 5, .ny = 3, .nz = 3});
  const double planes[] = {0.0, 1.0, 4.0 / 3.0, 5.0 / 3.0, 2.0, 3.0};
  for (VertexHandle v : expected.topology().vertices()) {
    Vec3 p = expected.position(v);
    p.x() = planes[static_cast<int>(std::lround(p.x()))];
    expected.set_position(v, p);
  }
  EXPECT_EQ(counts(mesh), counts(expected));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, expected, 1e-12).has_value());
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), sheets + 2);
  EXPECT_EQ(change.deleted_hexes.size(), 9u);
  EXPECT_EQ(change.created_hexes.size(), 27u);
  EXPECT_EQ(change.replaced_hexes.size(), 9u);
  EXPECT_TRUE(topology_errors(mesh).empty());
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
}

TEST(DiceSheet, CountsGrowByTheSheetsSize) {
  // A sheet of a grid across axis a has E edges, Q side quads and H hexes, counted by hand from the grid's
  // sizes; dicing it into k adds (k-1) E vertices, (k-1) (E + Q) edges, (k-1) (Q + H) quads, (k-1) H hexes.
  const GridOptions g{.nx = 2, .ny = 3, .nz = 4, .jitter = 0.15, .seed = 3};
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int axis = 0; axis < 3; ++axis)
    for (const int k : {2, 3, 5}) {
      HexMesh mesh = make_grid(g);
      const auto before = counts(mesh);
      const int b = n[(axis + 1) % 3];
      const int c = n[(axis + 2) % 3];
      const long long edges = (b + 1LL) * (c + 1);
      const long long quads = b * (c + 1LL) + c * (b + 1LL);
      const long long hexes = static_cast<long long>(b) * c;
      (void)dice_sheet(mesh, grid_edge(mesh, g, 0, 0, 0, axis), k);
      const std::array<long long, 4> expected{before[0] + (k - 1) * edges, before[1] + (k - 1) * (edges + quads),
                                              before[2] + (k - 1) * (quads + hexes), before[3] + (k - 1) * hexes};
      EXPECT_EQ(counts(mesh), expected) << "axis " << axis << ", k " << k;
      EXPECT_TRUE(topology_errors(mesh).empty());
      EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
      std::array<int, 3> longer{g.nx, g.ny, g.nz};
      longer[axis] += k - 1;
      EXPECT_TRUE(find_isomorphism(mesh.topology(), make_grid({.nx = longer[0], .ny = longer[1], .nz = longer[2]}).topology())
                      .has_value());
    }
}

TEST(DiceSheet, ExtractingOneNewSheetUndoesIt) {
  const GridOptions g{.nx = 3, .ny = 2, .nz = 2, .jitter = 0.15, .seed = 9};
  const HexMesh before = make_grid(g);
  HexMesh mesh = before;
  const TopologyChange change = dice_sheet(mesh, grid_edge(mesh, g, 1, 1, 1, 0), 2);
  const std::size_t sheets = HexDual::build(mesh.topology()).num_sheets();
  (void)extract_sheet(mesh, change.created_edges.front());  // a piece of a cut edge
  EXPECT_EQ(counts(mesh), counts(before));
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), sheets - 1);
  EXPECT_TRUE(find_isomorphism(mesh.topology(), before.topology()).has_value());
}

TEST(DiceSheet, CutsThePillowOfAnAtomicPillowAndTheSheetsThroughIt) {
  // After AP the mesh holds two hexes on one set of 8 vertices that share 5 quads. The pillow's own sheet
  // (4 edges, 4 side quads, 2 hexes) and a sheet through both pillow hexes are diced; the state stays
  // consistent, the counts follow the sheets' sizes, and each becomes two sheets like it.
  for (const int which : {0, 1}) {
    const GridOptions g{.nx = 1, .ny = 1, .nz = 2};
    HexMesh mesh = make_grid(g);
    const TopologyChange ap = atomic_pillow(mesh, test::quad_between(mesh, HexHandle(0), HexHandle(1)));
    const HexMesh pillowed = mesh;
    const HexTopology& t = mesh.topology();
    // The pillow sheet's edge joins a corner of the quad to its copy (the first created edge, as in
    // operation_dual_effects_test); the other is an x-edge of the grid, which the pillow hexes also have.
    const EdgeHandle edge = which == 0 ? ap.created_edges.front() : grid_edge(mesh, g, 0, 0, 1, 0);
    const HexDual dual = HexDual::build(t);
    const Sheet& sheet = dual.sheet(dual.sheet_of(edge));
    std::set<std::uint32_t> side_quads;
    for (EdgeHandle e : sheet.edges)
      for (QuadHandle q : t.quads_at_edge(e)) side_quads.insert(q.index());
    const long long e = static_cast<long long>(sheet.edges.size());
    const long long q = static_cast<long long>(side_quads.size());
    const long long h = static_cast<long long>(sheet.hexes.size());
    // By hand. The pillow sheet: aa', bb', cc', dd' in the 4 sides both pillow hexes share. The x-sheet: the
    // grid's 6 x-edges and the inner quad's 2 (a'b', c'd'); the grid's 7 quads along x with Q counted twice
    // (Q1 and Q2), the inner quad and the 2 sides along x; the 2 grid hexes and the 2 pillow hexes.
    const std::array<long long, 3> expected = which == 0 ? std::array<long long, 3>{4, 4, 2} : std::array<long long, 3>{8, 11, 4};
    EXPECT_EQ((std::array<long long, 3>{e, q, h}), expected) << which;
    const auto before = counts(mesh);
    const TopologyChange change = dice_sheet(mesh, edge, 2);
    EXPECT_EQ(counts(mesh), (std::array<long long, 4>{before[0] + e, before[1] + e + q, before[2] + q + h, before[3] + h}))
        << which;
    EXPECT_TRUE(test::broken_incidences(mesh).empty()) << which;
    // Two sheets where there was one, each as the old one was: as many hexes and edges, as closed, with the
    // same Euler characteristic (the pillow's: a sphere of 2 hexes).
    const HexDual diced = HexDual::build(t);
    EXPECT_EQ(diced.num_sheets(), dual.num_sheets() + 1);
    const Sheet& first = diced.sheet(diced.sheet_of(change.created_edges.front()));     // a piece at the start
    const Sheet& second = diced.sheet(diced.sheet_of(change.created_edges[1]));         // the piece after it
    EXPECT_NE(diced.sheet_of(change.created_edges.front()), diced.sheet_of(change.created_edges[1]));
    for (const Sheet* piece : {&first, &second}) {
      EXPECT_EQ(piece->hexes.size(), sheet.hexes.size()) << which;
      EXPECT_EQ(piece->edges.size(), sheet.edges.size()) << which;
      EXPECT_EQ(piece->closed(), sheet.closed()) << which;
      EXPECT_EQ(piece->euler_characteristic, sheet.euler_characteristic) << which;
    }
    // Extraction cannot take a piece out again here: the result would be the pillow state itself, two quads
    // on one set of vertices, which extract_sheet refuses by design.
    EXPECT_THROW((void)extract_sheet(mesh, change.created_edges.front()), OperationError);
    EXPECT_EQ(counts(mesh)[3], counts(pillowed)[3] + h);
  }
}

// The z-coordinates of the vertices, rounded to 1e-9, each with how many vertices are there.
std::map<double, int> vertices_by_height(const HexMesh& mesh) {
  std::map<double, int> heights;
  for (VertexHandle v : mesh.topology().vertices()) ++heights[std::round(mesh.position(v).z() * 1e9) / 1e9];
  return heights;
}

TEST(DiceSheet, GradedThicknessesRunAcrossTheSheetFromTheEdgesFirstVertex) {
  // The layer 0 < z < 1 of a 2x2x2 grid into sheets 1 : 2 : 4 thick from the given edge's first vertex:
  // the planes z = 1/7 and 3/7 (from the bottom) or 4/7 and 6/7 (from the top), 9 vertices on each, on
  // every one of the layer's 9 vertical edges: the direction is carried across the whole sheet.
  const GridOptions g{.nx = 2, .ny = 2, .nz = 2};
  for (const bool reversed : {false, true}) {
    HexMesh mesh = make_grid(g);
    const EdgeHandle e = grid_edge(mesh, g, 1, 1, 0, 2);
    const bool from_bottom = (mesh.position(mesh.topology().edge_vertices(e)[0]).z() == 0.0) != reversed;
    std::vector<double> thicknesses{1.0, 2.0, 4.0};
    if (reversed) std::reverse(thicknesses.begin(), thicknesses.end());
    (void)dice_sheet(mesh, e, thicknesses);
    const std::map<double, int> expected =
        from_bottom ? std::map<double, int>{{0, 9}, {std::round(1e9 / 7) / 1e9, 9}, {std::round(3e9 / 7) / 1e9, 9}, {1, 9}, {2, 9}}
                    : std::map<double, int>{{0, 9}, {std::round(4e9 / 7) / 1e9, 9}, {std::round(6e9 / 7) / 1e9, 9}, {1, 9}, {2, 9}};
    EXPECT_EQ(vertices_by_height(mesh), expected) << (reversed ? "reversed" : "as given");
    EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
  }
}

TEST(DiceSheet, GradedByNameStartsAtTheFromVertex) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const OperationCall call = parse_operation("dice-sheet edge@0,0,0.5 1,2,4 from=vertex@0,0,1");
  const OperationCall resolved = resolve_operation(mesh, call);
  EXPECT_NE(resolved.text.find(" 1,2,4 from=vertex:9"), std::string::npos) << resolved.text;  // (0,0,1) is vertex 9
  (void)apply_operation(mesh, call);
  const std::map<double, int> expected{{0, 9}, {std::round(4e9 / 7) / 1e9, 9}, {std::round(6e9 / 7) / 1e9, 9}, {1, 9}, {2, 9}};
  EXPECT_EQ(vertices_by_height(mesh), expected);
  // Not symmetric and no side named: a parse error; a from= vertex not at an end of the edge: refused.
  EXPECT_THROW((void)parse_operation("dice-sheet edge:0 1,2"), std::invalid_argument);
  EXPECT_NO_THROW((void)parse_operation("dice-sheet edge:0 1,2,1"));
  EXPECT_THROW((void)parse_operation("dice-sheet edge:0 1,2 vertex:0"), std::invalid_argument);
  EXPECT_THROW((void)parse_operation("dice-sheet edge:0 1,2 from=edge:0"), std::invalid_argument);
  try {
    (void)apply_operation(mesh, parse_operation("dice-sheet edge@0,0,1.5 1,2 from=vertex@2,2,2"));
    ADD_FAILURE() << "applied";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "from-an-end");
  }
  // A point naming both ends of the edge: graded thicknesses could start at either, so the call is refused
  // as ambiguous; even ones give one mesh either way.
  try {
    (void)resolve_operation(mesh, parse_operation("dice-sheet edge@0,0,1.5 1,2,4 from=vertex@0,0,1.5"));
    ADD_FAILURE() << "resolved";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "unambiguous-selection");
  }
  EXPECT_NO_THROW((void)resolve_operation(mesh, parse_operation("dice-sheet edge@0,0,1.5 1,2,1 from=vertex@0,0,1.5")));
  // A call made in code, without the text: written back with its count or thicknesses.
  OperationCall made;
  made.name = "dice-sheet";
  made.arguments.push_back(parse_selector("edge:0"));
  made.parts = 3;
  EXPECT_EQ(resolve_operation(mesh, made).text, "dice-sheet edge:0 3");
  made.parts.reset();
  made.thicknesses = {1.0, 0.5, 1.0};
  EXPECT_EQ(resolve_operation(mesh, made).text, "dice-sheet edge:0 1,0.5,1");
  for (const char* bad : {"dice-sheet edge@0,0,1.5 1,0,1", "dice-sheet edge@0,0,1.5 1,-1,1", "dice-sheet edge@0,0,1.5 1,inf,1"}) {
    try {
      (void)apply_operation(mesh, parse_operation(bad));
      ADD_FAILURE() << bad;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "thicknesses-positive") << bad;
    } catch (const std::invalid_argument&) {
      // a number the parser refuses is refused as well
    }
  }
}

TEST(DiceSheet, AOneSidedSheetTakesOnlySymmetricThicknesses) {
  HexMesh mesh = test::half_twisted_ring(12);
  ASSERT_TRUE(topology_errors(mesh).empty());
  const HexTopology& t = mesh.topology();
  EdgeHandle a_edge = t.find_edge(VertexHandle(0), VertexHandle(1));  // section 0, b = 0, along a
  ASSERT_TRUE(a_edge.is_valid());
  const HexDual dual = HexDual::build(t);
  ASSERT_FALSE(dual.sheet(dual.sheet_of(a_edge)).orientable);
  const std::string before = fingerprint(mesh);
  const std::vector<double> graded{1.0, 2.0};
  try {
    (void)dice_sheet(mesh, a_edge, graded);
    ADD_FAILURE() << "diced";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "sheet-two-sided");
  }
  EXPECT_EQ(fingerprint(mesh), before);
  // Into 3 even sheets: the two outer ones are one sheet (the band's edge, doubled), the middle one a band.
  (void)dice_sheet(mesh, a_edge, 3);
  EXPECT_TRUE(topology_errors(mesh).empty());
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
  EXPECT_EQ(HexDual::build(t).num_sheets(), dual.num_sheets() + 1);
}

TEST(DiceSheet, CutsASheetThatCrossesItselfInBothDirections) {
  // Where a sheet crosses itself a hex has 8 of its edges (two of its directions are the sheet's): dicing
  // into k cuts such a hex into k^2 pieces, one with 4 into k. Both new sheets cross themselves (and each
  // other) where the old one crossed itself.
  auto [mesh, edge] = test::self_intersecting_sheet();
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  ASSERT_TRUE(dual.sheet(dual.sheet_of(edge)).self_intersecting);
  std::set<std::uint32_t> in_sheet;
  for (EdgeHandle e : dual.sheet(dual.sheet_of(edge)).edges) in_sheet.insert(e.index());
  const int k = 3;
  long long hexes = 0;
  int crossing = 0;
  for (HexHandle h : t.hexes()) {
    std::set<std::uint32_t> edges;
    for (QuadHandle q : t.hex_quads(h))
      for (EdgeHandle e : t.quad_edges(q))
        if (in_sheet.contains(e.index())) edges.insert(e.index());
    hexes += edges.size() == 8 ? k * k : edges.size() == 4 ? k : edges.empty() ? 1 : -1000;
    crossing += edges.size() == 8;
  }
  EXPECT_GT(crossing, 0);
  (void)dice_sheet(mesh, edge, k);
  EXPECT_EQ(static_cast<long long>(t.num_hexes()), hexes);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  const HexDual diced = HexDual::build(t);
  EXPECT_EQ(diced.num_sheets(), dual.num_sheets() + k - 1);
  int self_intersecting = 0;
  for (const Sheet& sheet : diced.sheets()) self_intersecting += sheet.self_intersecting;
  EXPECT_EQ(self_intersecting, k);
  // A crossing hex into 32^2 = 1024 pieces is refused (at most 1000 pieces of one hex), the mesh unchanged.
  auto [again, same_edge] = test::self_intersecting_sheet();
  const std::string before = fingerprint(again);
  try {
    (void)dice_sheet(again, same_edge, 32);
    ADD_FAILURE() << "diced";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "pieces-per-hex");
  }
  EXPECT_EQ(fingerprint(again), before);
}

TEST(DiceSheet, CutsAHexTheSheetCrossesThreeTimesIntoPartsCubed) {
  // Where a sheet crosses itself three times a hex has all 12 edges in it: dicing into k cuts it into k^3
  // pieces, like uniform refinement. Curved dicing there takes the Coons interpolation of the hex's faces;
  // on this box (flat faces, straight creases) it must give straight dicing's trilinear points exactly,
  // and the piece at the hex's centre has the trilinear centre, the mean of the 8 corners, as a corner.
  auto [mesh, edge] = test::triply_crossing_sheet();
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  std::set<std::uint32_t> in_sheet;
  for (EdgeHandle e : dual.sheet(dual.sheet_of(edge)).edges) in_sheet.insert(e.index());
  const int k = 2;
  long long hexes = 0;
  std::vector<Vec3> centres;  // of the hexes crossed three times
  for (HexHandle h : t.hexes()) {
    std::set<std::uint32_t> edges;
    for (QuadHandle q : t.hex_quads(h))
      for (EdgeHandle e : t.quad_edges(q))
        if (in_sheet.contains(e.index())) edges.insert(e.index());
    hexes += edges.size() == 12 ? k * k * k : edges.size() == 8 ? k * k : edges.size() == 4 ? k : edges.empty() ? 1 : -1000;
    if (edges.size() == 12) centres.push_back(mesh.centroid(h));
  }
  ASSERT_FALSE(centres.empty());
  HexMesh straight = mesh;
  HexMesh curved = mesh;
  (void)dice_sheet(straight, edge, k);
  (void)dice_sheet(curved, edge, k, {.curved_boundary = true});
  EXPECT_EQ(static_cast<long long>(straight.topology().num_hexes()), hexes);
  EXPECT_TRUE(test::broken_incidences(straight).empty());
  EXPECT_EQ(HexDual::build(straight.topology()).num_sheets(), dual.num_sheets() + k - 1);
  ASSERT_EQ(counts(curved), counts(straight));
  for (VertexHandle v : straight.topology().vertices())
    EXPECT_LT((straight.position(v) - curved.position(v)).norm(), 1e-12) << v.index();
  for (const Vec3& centre : centres) {
    double nearest = std::numeric_limits<double>::infinity();
    for (VertexHandle v : straight.topology().vertices()) nearest = std::min(nearest, (straight.position(v) - centre).norm());
    EXPECT_LT(nearest, 1e-12) << centre.transpose();
  }
}

TEST(DiceSheet, KeepsHexQuadAndVertexLabels) {
  // Hexes labelled by their x-layer, the sides labelled 1-6 (make_grid), the vertices on z = 0 a node set:
  // after dicing the middle x-layer and a z-layer every piece keeps its label, every boundary quad its
  // side's, and exactly the vertices on z = 0 are in the node set.
  const GridOptions g{.nx = 3, .ny = 2, .nz = 2, .label_sides = true};
  HexMesh mesh = make_grid(g);
  for (HexHandle h : mesh.topology().hexes()) mesh.set_hex_label(h, 10 + static_cast<int>(mesh.centroid(h).x()));
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v).z() == 0.0) mesh.set_vertex_label(v, 7);
  const TopologyChange across_x = dice_sheet(mesh, grid_edge(mesh, g, 1, 0, 0, 0), 2);
  const TopologyChange across_z = dice_sheet(mesh, grid_edge(mesh, g, 0, 0, 0, 2), 4);
  EXPECT_TRUE(across_x.lost_quad_labels.empty());
  EXPECT_TRUE(across_z.lost_quad_labels.empty());
  const HexTopology& t = mesh.topology();
  for (HexHandle h : t.hexes()) EXPECT_EQ(mesh.hex_label(h), 10 + static_cast<int>(mesh.centroid(h).x()));
  const Vec3 size(3.0, 2.0, 2.0);
  const auto side_label = [&](const Vec3& c) {  // make_grid's: 1, 2 at x = 0, 3; 3, 4 for y; 5, 6 for z
    for (int axis = 0; axis < 3; ++axis) {
      if (c[axis] == 0.0) return 1 + 2 * axis;
      if (c[axis] == size[axis]) return 2 + 2 * axis;
    }
    return 0;
  };
  for (QuadHandle q : t.quads())
    EXPECT_EQ(mesh.quad_label(q), t.is_boundary(q) ? side_label(mesh.centroid(q)) : 0)
        << "quad at " << mesh.centroid(q).transpose();
  for (VertexHandle v : t.vertices()) EXPECT_EQ(mesh.vertex_label(v), mesh.position(v).z() == 0.0 ? 7 : 0);
}

TEST(DiceSheet, ANewVertexInsideTheMeshJoinsNoNodeSet) {
  // A plate one hex thick with its top and bottom vertices in node set 4, diced through its thickness: the
  // new vertex inside the plate (at its centre) is in no node set; those on its rim are (see dice_sheet.h).
  const GridOptions g{.nx = 2, .ny = 2, .nz = 1};
  HexMesh mesh = make_grid(g);
  for (VertexHandle v : mesh.topology().vertices()) mesh.set_vertex_label(v, 4);
  (void)dice_sheet(mesh, grid_edge(mesh, g, 1, 1, 0, 2), 2);
  int rim = 0;
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);
    if (p.z() != 0.5) continue;
    const bool inside = p.x() == 1.0 && p.y() == 1.0;
    EXPECT_EQ(mesh.vertex_label(v), inside ? 0 : 4) << p.transpose();
    rim += !inside;
  }
  EXPECT_EQ(rim, 8);
}

TEST(DiceSheet, KeepsTheRealMeshesValid) {
  // Published meshes (cinolib, MFEM, OpenVolumeMesh), each sheet of a sample diced into 3: no hex inverted
  // or degenerate, and 2 more sheets each time (their sheets are two-sided).
  HEXDUAL_REQUIRE_SHARED_DATA();
  int diced_sheets = 0;
  for (const char* name : {"fichera.vtk", "beam-hex.vtk", "Cylinder.ovm", "rockerarm.mesh"}) {
    const HexMesh mesh = read_mesh(test::shared_data() / "real" / name).mesh;
    const HexDual dual = HexDual::build(mesh.topology());
    ASSERT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u) << name;
    const std::size_t step = std::max<std::size_t>(1, dual.num_sheets() / 12);
    for (std::size_t i = 0; i < dual.num_sheets(); i += step) {
      const Sheet& sheet = dual.sheets()[i];
      if (!sheet.orientable || sheet.self_intersecting) continue;
      HexMesh diced = mesh;
      (void)dice_sheet(diced, sheet.edges.front(), 3);
      const auto quality = summarize_scaled_jacobian(diced);
      EXPECT_EQ(quality.num_inverted, 0u) << name << ", sheet " << i;
      EXPECT_EQ(quality.num_degenerate, 0u) << name << ", sheet " << i;
      EXPECT_EQ(HexDual::build(diced.topology()).num_sheets(), dual.num_sheets() + 2) << name << ", sheet " << i;
      ++diced_sheets;
    }
  }
  EXPECT_GE(diced_sheets, 40);
}

TEST(DiceSheet, RefusalsChangeNothing) {
  const GridOptions g{.nx = 2, .ny = 2, .nz = 2};
  HexMesh mesh = make_grid(g);
  const std::string before = fingerprint(mesh);
  const EdgeHandle e = grid_edge(mesh, g, 0, 0, 0, 0);
  const auto precondition = [&](EdgeHandle edge, int parts) {
    try {
      (void)dice_sheet(mesh, edge, parts);
    } catch (const OperationError& error) {
      EXPECT_EQ(error.operation(), "dice-sheet");
      return error.precondition();
    }
    return std::string("applied");
  };
  EXPECT_EQ(precondition(EdgeHandle(100000), 2), "edge-exists");
  for (const int parts : {-3, 0, 1, max_dice_parts + 1}) EXPECT_EQ(precondition(e, parts), "parts-in-range") << parts;
  EXPECT_EQ(fingerprint(mesh), before);
}

TEST(DiceSheet, RefusesAHexWhoseFacesHoldDifferentEdgesOnOnePairOfCorners) {
  // The kernel holds it, but its pieces could not be made consistently, so dicing refuses it and changes
  // nothing.
  auto [mesh, edge] = test::hex_with_two_edges_on_one_side();
  const std::string before = fingerprint(mesh);
  try {
    (void)dice_sheet(mesh, edge, 2);
    ADD_FAILURE() << "diced";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "hex-faces-share-edges");
  }
  EXPECT_EQ(fingerprint(mesh), before);
}

TEST(DiceSheet, UndoAndRedoThroughTheJournal) {
  const GridOptions g{.nx = 2, .ny = 2, .nz = 2, .jitter = 0.15, .seed = 1, .label_sides = true};
  HexMesh mesh = make_grid(g);
  test::expect_exact_undo_redo(mesh, [&] { return dice_sheet(mesh, grid_edge(mesh, g, 0, 1, 1, 1), 3); });
}

TEST(DiceSheet, ByNameWithAPointAndACount) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 1, .nz = 1});
  const OperationCall call = parse_operation("dice-sheet edge@0.5,0,0 4");
  ASSERT_TRUE(call.parts.has_value());
  EXPECT_EQ(*call.parts, 4);
  // The point is the centroid of the x-edge at the origin: its sheet is the first column's x-edges.
  const OperationCall resolved = resolve_operation(mesh, call);
  EXPECT_EQ(resolved.text, "dice-sheet edge:" + std::to_string(*resolved.arguments.front().id) + " 4");
  (void)apply_operation(mesh, call);
  EXPECT_EQ(mesh.topology().num_hexes(), 5u);
  for (const char* bad : {"dice-sheet edge:0", "dice-sheet edge:0 two", "dice-sheet edge:0 2 3", "dice-sheet quad:0 2"})
    EXPECT_THROW((void)parse_operation(bad), std::invalid_argument) << bad;
  EXPECT_THROW((void)apply_operation(mesh, parse_operation("dice-sheet edge:0 1")), OperationError);
}

// An edge around test::annulus's ring (its ends at one radius and height, at angles 0 and 2 pi / n) on
// the cylinder of `radius` at z = 0: its sheet is the plane of every edge around between those angles.
EdgeHandle edge_around(const HexMesh& mesh, double radius) {
  for (EdgeHandle e : mesh.topology().edges()) {
    const auto ends = mesh.topology().edge_vertices(e);
    const Vec3 a = mesh.position(ends[0]);
    const Vec3 b = mesh.position(ends[1]);
    if (a.z() == 0 && b.z() == 0 && std::abs(a.norm() - radius) < 1e-9 && std::abs(b.norm() - radius) < 1e-9 &&
        std::min(a.y(), b.y()) == 0 && std::max(a.y(), b.y()) > 0 && a.x() > 0 && b.x() > 0)
      return e;
  }
  ADD_FAILURE() << "no edge around at radius " << radius;
  return {};
}

TEST(DiceSheet, CurvedBoundaryPutsTheNewVerticesOnTheSurface) {
  // The sheet crosses the ring's 4 rims (creases) and its 2 radial edges on each cap: the rims' new
  // vertices go on the circles, and nothing else moves.
  const HexMesh coarse = test::annulus(16);
  for (const int parts : {2, 3}) {
    HexMesh straight = coarse;
    HexMesh curved = coarse;
    (void)dice_sheet(straight, edge_around(coarse, 1.5), parts);
    (void)dice_sheet(curved, edge_around(coarse, 1.5), parts, {.curved_boundary = true});
    EXPECT_EQ(counts(curved), counts(straight));
    EXPECT_EQ(topology_errors(curved), std::vector<std::string>{});
    // A chord of the outer circle is up to R (1 - cos(pi / 16)) = 0.029 inside it (0.026 at its thirds).
    EXPECT_GT(test::off_the_cylinders(straight), 0.02) << parts;
    EXPECT_LT(test::off_the_cylinders(curved), 1e-3) << parts;
    for (VertexHandle v : coarse.topology().vertices()) EXPECT_EQ(curved.position(v), coarse.position(v));
    for (VertexHandle v : curved.topology().vertices())  // the caps stay flat
      EXPECT_NEAR(std::abs(curved.position(v).z() - 0.25), 0.25, 1e-12) << curved.position(v).transpose();
    EXPECT_EQ(summarize_scaled_jacobian(curved).num_inverted, 0u);
    EXPECT_GE(summarize_scaled_jacobian(curved).min_scaled_jacobian,
              summarize_scaled_jacobian(straight).min_scaled_jacobian - 1e-9);
  }
}

TEST(DiceSheet, CurvedBoundaryKeepsAThinLayerAtAConcaveWallValid) {
  // A layer 0.01 thick on the inner cylinder, whose curve bulges 0.019 into the ring, through the layer:
  // the layer's pieces get their new vertices pulled back towards the chord until none is inverted, while
  // the outer cylinder's new vertices stay on it.
  const HexMesh coarse = test::annulus(16, {1.0, 1.01, 1.5});
  HexMesh curved = coarse;
  (void)dice_sheet(curved, edge_around(coarse, 1.0), 2, {.curved_boundary = true});
  EXPECT_EQ(summarize_scaled_jacobian(curved).num_inverted, 0u);
  double inner = 0.0, outer = 0.0;  // the largest distance of a vertex from the inner and outer cylinders
  for (VertexHandle v : curved.topology().vertices()) {
    const double r = std::hypot(curved.position(v).x(), curved.position(v).y());
    if (r < 1.005) inner = std::max(inner, std::abs(r - 1.0));
    if (r > 1.4) outer = std::max(outer, std::abs(r - 1.5));
  }
  EXPECT_GT(inner, 1e-3);  // pulled back: on the curve it would be within 1e-3
  EXPECT_LT(outer, 1e-3);
}

TEST(DiceSheet, CurvedBoundaryLeavesFlatBoundariesAsTheStraightPlacement) {
  // A box's faces are flat and its creases straight: curved dicing places every vertex as straight dicing,
  // also graded and where a sheet crosses itself (the Coons interpolation inside the crossing quads then
  // gives their bilinear image).
  const GridOptions g{.nx = 3, .ny = 2, .nz = 2, .spacing = {1.0, 0.5, 2.0}, .jitter = 0.1, .seed = 3};
  const HexMesh box = make_grid(g);
  const std::vector<double> graded{1.0, 2.0, 4.0};
  std::vector<std::tuple<HexMesh, EdgeHandle, std::vector<double>>> cases{
      {box, grid_edge(box, g, 1, 0, 0, 0), {1.0, 1.0, 1.0}}, {box, grid_edge(box, g, 0, 1, 1, 2), graded}};
  auto [crossing, edge] = test::self_intersecting_sheet();
  // Its inner vertices moved a little, so that the crossing quads are not parallelograms.
  std::vector<char> on_boundary(crossing.topology().vertex_capacity(), 0);
  for (QuadHandle q : crossing.topology().boundary_quads())
    for (VertexHandle v : crossing.topology().quad_vertices(q)) on_boundary[v.index()] = 1;
  for (VertexHandle v : crossing.topology().vertices())
    if (!on_boundary[v.index()])
      crossing.set_position(v, crossing.position(v) + 0.04 * Vec3(std::sin(v.index()), std::cos(3.0 * v.index()), std::sin(7.0 * v.index())));
  cases.emplace_back(crossing, edge, std::vector<double>{1.0, 1.0, 1.0});
  for (auto& [mesh, e, thicknesses] : cases) {
    HexMesh straight = mesh;
    HexMesh curved = mesh;
    (void)dice_sheet(straight, e, thicknesses);
    (void)dice_sheet(curved, e, thicknesses, {.curved_boundary = true, .feature_angle_degrees = 20});
    ASSERT_EQ(counts(curved), counts(straight));
    for (VertexHandle v : straight.topology().vertices())
      EXPECT_LT((straight.position(v) - curved.position(v)).norm(), 1e-12) << v.index();
  }
}

TEST(DiceSheet, CurvedRefusesABadFeatureAngleAndUndoesExactly) {
  HexMesh mesh = test::annulus(16);
  const EdgeHandle e = edge_around(mesh, 1.5);
  const std::string before = fingerprint(mesh);
  for (const double angle : {0.0, -5.0, 180.0, std::nan("")}) {
    try {
      (void)dice_sheet(mesh, e, 2, {.curved_boundary = true, .feature_angle_degrees = angle});
      ADD_FAILURE() << angle;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "feature-angle-in-range");
    }
    EXPECT_THROW(check_dice_sheet(mesh, e, 2, {.curved_boundary = true, .feature_angle_degrees = angle}), OperationError);
  }
  EXPECT_EQ(fingerprint(mesh), before);
  (void)dice_sheet(mesh, e, 2, {.feature_angle_degrees = 0.0});  // the angle is read only with curves
  HexMesh thin = test::annulus(16, {1.0, 1.01, 1.5});  // with pull-back moves in the same edit
  test::expect_exact_undo_redo(thin, [&] { return dice_sheet(thin, edge_around(thin, 1.0), 3, {.curved_boundary = true}); });
}

TEST(DiceSheet, CurvedByName) {
  HexMesh mesh = test::annulus(16);
  const std::string edge = "edge:" + std::to_string(edge_around(mesh, 1.5).index());
  HexMesh by_library = mesh;
  (void)dice_sheet(by_library, edge_around(mesh, 1.5), 2, {.curved_boundary = true, .feature_angle_degrees = 45});
  for (const std::string line : {"dice-sheet " + edge + " 2 curved=45", "dice-sheet " + edge + " 1,1 curved=+45"}) {
    const OperationCall call = parse_operation(line);
    EXPECT_TRUE(call.curved);
    EXPECT_EQ(call.feature_angle, 45.0);
    EXPECT_EQ(resolve_operation(mesh, call).text, "dice-sheet " + edge + " " + call.thickness_text + " curved=45");
    HexMesh by_name = mesh;
    (void)apply_operation(by_name, call);
    EXPECT_EQ(fingerprint(by_name), fingerprint(by_library)) << line;
  }
  const OperationCall plain = parse_operation("dice-sheet edge:0 1,2 curved from=vertex:0");
  EXPECT_TRUE(plain.curved);
  EXPECT_FALSE(plain.feature_angle.has_value());
  EXPECT_EQ(plain.arguments.size(), 2u);
  EXPECT_EQ(resolve_operation(mesh, plain).text, "dice-sheet edge:0 1,2 from=vertex:0 curved");
  for (const char* bad : {"dice-sheet edge:0 2 curved curved", "dice-sheet edge:0 2 curved=", "dice-sheet edge:0 2 curved=x",
                          "dice-sheet edge:0 2 curve", "dice-sheet edge:0 1,2 from=vertex:0 curved curved=3"})
    EXPECT_THROW((void)parse_operation(bad), std::invalid_argument) << bad;
  try {
    (void)apply_operation(mesh, parse_operation("dice-sheet " + edge + " 2 curved=200"));
    ADD_FAILURE() << "applied";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "feature-angle-in-range");
  }
}

}  // namespace
}  // namespace hexdual
