#include "hexdual/dual/sheet_diagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "dual/dual_test_meshes.h"
#include "hexdual/dual/sheet_diagram_svg.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/atomic_pillow.h"
#include "test_support.h"

namespace hexdual {
namespace {

HexMesh grid(int nx, int ny, int nz) {
  GridOptions options;
  options.nx = nx;
  options.ny = ny;
  options.nz = nz;
  return make_grid(options);
}

struct Diagrams {
  HexMesh mesh;
  HexDual dual;
  std::vector<SheetDiagram> diagrams;
};

Diagrams diagrams_of(HexMesh mesh) {
  HexDual dual = HexDual::build(mesh.topology());
  std::vector<SheetDiagram> diagrams = build_sheet_diagrams(mesh.topology(), dual);
  return {std::move(mesh), std::move(dual), std::move(diagrams)};
}

// The first diagram of a sheet without boundary (a pillow's closed sheet), or nullptr.
const SheetDiagram* closed_sheet(const Diagrams& d) {
  const auto found = std::find_if(d.diagrams.begin(), d.diagrams.end(),
                                  [](const SheetDiagram& s) { return s.boundary_loops.empty(); });
  return found == d.diagrams.end() ? nullptr : &*found;
}

// (hex vertices, boundary vertices, edges, boundary segments, faces) of one diagram.
using Counts = std::array<std::size_t, 5>;

Counts counts(const SheetDiagram& d) {
  return {d.num_hex_vertices(), d.num_boundary_vertices(), d.edges.size(), d.boundary.size(), d.faces.size()};
}

std::multiset<Counts> all_counts(const std::vector<SheetDiagram>& diagrams) {
  std::multiset<Counts> result;
  for (const SheetDiagram& d : diagrams) result.insert(counts(d));
  return result;
}

// Each vertex not on the outer cycle is the mean of its neighbours (with multiplicity): the largest distance.
double tutte_residual(int n, const std::vector<GraphEdge>& edges, const std::vector<Vec2>& positions,
                      const std::vector<bool>& on_circle) {
  std::vector<Vec2> sum(static_cast<std::size_t>(n), Vec2::Zero());
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  for (const GraphEdge& e : edges) {
    if (e.a == e.b) continue;
    sum[e.a] += positions[e.b];
    sum[e.b] += positions[e.a];
    ++degree[e.a];
    ++degree[e.b];
  }
  double worst = 0;
  for (int v = 0; v < n; ++v) {
    if (on_circle[v] || degree[v] == 0) continue;
    worst = std::max(worst, (positions[v] - sum[v] / degree[v]).norm());
  }
  return worst;
}

std::vector<GraphEdge> graph_of(const SheetDiagram& d) {
  std::vector<GraphEdge> edges;
  for (const DiagramEdge& e : d.edges) edges.push_back({e.a, e.b});
  for (const BoundarySegment& s : d.boundary) edges.push_back({s.a, s.b});
  return edges;
}

// The fallback for a collapsed Tutte layout: the free vertices on the circle of radius 1/2, all distinct.
void expect_inner_ring(const SheetDiagram& d, const std::vector<bool>& on_circle) {
  std::set<std::pair<long long, long long>> points;
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    if (on_circle[v]) continue;
    EXPECT_NEAR(d.positions[v].norm(), 0.5, 1e-12);
    points.emplace(std::llround(d.positions[v].x() * 1e6), std::llround(d.positions[v].y() * 1e6));
  }
  EXPECT_EQ(points.size(), d.vertices.size() - d.outer_cycle.size());
}

// How many pairs of the diagram's segments (edges and boundary segments) with no end in common cross.
int crossings(const SheetDiagram& d) {
  const std::vector<GraphEdge> segments = graph_of(d);
  const auto cross = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
  };
  int count = 0;
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      const GraphEdge a = segments[i], b = segments[j];
      if (a.a == b.a || a.a == b.b || a.b == b.a || a.b == b.b) continue;
      const Vec2 &p = d.positions[a.a], &q = d.positions[a.b];
      const Vec2 &r = d.positions[b.a], &t = d.positions[b.b];
      if (cross(p, q, r) * cross(p, q, t) < 0 && cross(r, t, p) * cross(r, t, q) < 0) ++count;
    }
  return count;
}

// An annulus: the outer loop on the unit circle, the inner on the inner circle, the rest between them.
void expect_annulus_layout(const SheetDiagram& d) {
  std::vector<int> where(d.vertices.size(), 0);  // 1 outer loop, 2 inner loop
  for (int v : d.outer_cycle) where[v] = 1;
  for (int v : d.inner_cycle) where[v] = 2;
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    const double r = d.positions[v].norm();
    if (where[v] == 1) EXPECT_NEAR(r, 1.0, 1e-12);
    else if (where[v] == 2) EXPECT_NEAR(r, d.inner_radius, 1e-12);
    else EXPECT_TRUE(r > d.inner_radius - 1e-12 && r < 1.0) << r;
  }
}

void expect_tutte(const SheetDiagram& d) {
  if (d.layout == DiagramLayoutKind::annulus) return expect_annulus_layout(d);
  std::vector<bool> on_circle(d.vertices.size(), false), fixed(d.vertices.size(), false);
  for (int v : d.outer_cycle) on_circle[v] = fixed[v] = true;
  if (d.spread_inner_ring) return expect_inner_ring(d, on_circle);
  EXPECT_LT(tutte_residual(static_cast<int>(d.vertices.size()), graph_of(d), d.positions, fixed), 1e-12);
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    if (on_circle[v]) {
      EXPECT_NEAR(d.positions[v].norm(), 1.0, 1e-12);
    } else {
      EXPECT_LT(d.positions[v].norm(), 1.0);  // inside the circle, the hull of a regular polygon's corners
    }
  }
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

// A tiny XML check: every tag closes in order, attributes are quoted, no stray '&'.
bool well_formed_xml(const std::string& text) {
  std::vector<std::string> open;
  std::size_t at = 0;
  if (text.find('&') != std::string::npos) return false;
  while ((at = text.find('<', at)) != std::string::npos) {
    const std::size_t close = text.find('>', at);
    if (close == std::string::npos) return false;
    const std::string tag = text.substr(at + 1, close - at - 1);
    at = close + 1;
    if (tag.empty() || tag.front() == '?') continue;
    if (occurrences(tag, "\"") % 2 != 0) return false;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  return open.empty();
}

// ---- Tutte embedding on hand-made graphs -----------------------------------------------------------------

TEST(TutteEmbedding, InteriorVerticesAtTheMeanOfTheirNeighbours) {
  // A hexagon 0..5 on the circle; 6 joined to 0, 1, 2, 7; 7 joined to 3, 4, 5, 6 and twice to 4.
  const std::vector<GraphEdge> edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 0}, {6, 0}, {6, 1},
                                     {6, 2}, {6, 7}, {7, 3}, {7, 4}, {7, 5}, {7, 4}, {6, 6}};
  const auto circle = points_on_unit_circle(6);
  std::vector<std::optional<Vec2>> fixed(8);
  for (int i = 0; i < 6; ++i) fixed[i] = circle[i];
  const auto positions = tutte_embedding(8, edges, fixed);
  std::vector<bool> on_circle{true, true, true, true, true, true, false, false};
  EXPECT_LT(tutte_residual(8, edges, positions, on_circle), 1e-12);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(positions[i], circle[i]);
  EXPECT_LT(positions[6].norm(), 1.0);
  EXPECT_LT(positions[7].norm(), 1.0);
}

TEST(TutteEmbedding, UnanchoredComponentIsPinnedAtTheOrigin) {
  const std::vector<GraphEdge> edges{{0, 1}, {1, 2}, {2, 0}, {3, 4}};
  const auto circle = points_on_unit_circle(3);
  std::vector<std::optional<Vec2>> fixed{circle[0], circle[1], circle[2], std::nullopt, std::nullopt, std::nullopt};
  const auto positions = tutte_embedding(6, edges, fixed);
  EXPECT_EQ(positions[3], Vec2::Zero());
  EXPECT_LT(positions[4].norm(), 1e-12);
  EXPECT_EQ(positions[5], Vec2::Zero());
}

TEST(TutteEmbedding, CirclePointsAreCounterClockwiseFromTheTop) {
  const auto points = points_on_unit_circle(4);
  EXPECT_NEAR(points[0].y(), 1.0, 1e-15);
  EXPECT_NEAR(points[1].x(), -1.0, 1e-15);
}

// ---- diagrams of hand-counted meshes ---------------------------------------------------------------------

TEST(SheetDiagram, SingleHexHasThreeTriangleFannedDiagrams) {  // paper, Figure 2
  const Diagrams d = diagrams_of(grid(1, 1, 1));
  ASSERT_EQ(d.diagrams.size(), 3U);
  for (const SheetDiagram& diagram : d.diagrams) {
    EXPECT_EQ(counts(diagram), (Counts{1, 4, 4, 4, 4}));
    EXPECT_EQ(diagram.euler_characteristic(), 1);
    EXPECT_EQ(diagram.layout, DiagramLayoutKind::disk);
    EXPECT_FALSE(diagram.layout_may_overlap);
    ASSERT_EQ(diagram.boundary_loops.size(), 1U);
    EXPECT_EQ(diagram.boundary_loops[0].size(), 4U);
    EXPECT_EQ(diagram.topology_name(), "disk");
    for (const DiagramFace& face : diagram.faces) {
      EXPECT_EQ(face.vertices.size(), 3U);  // boundary vertex, the hex, boundary vertex
      EXPECT_EQ(face.edges.size(), 2U);
      EXPECT_GE(face.boundary_segment, 0);
    }
    EXPECT_NEAR(diagram.positions[0].norm(), 0.0, 1e-12);  // the hex at the centre of its 4 boundary quads
    for (const DiagramEdge& e : diagram.edges) {
      EXPECT_NE(e.crossing_sheet, diagram.sheet);
      EXPECT_TRUE(e.chord.is_valid());
    }
  }
}

TEST(SheetDiagram, ThreeByThreeByOneGrid) {
  const Diagrams d = diagrams_of(grid(3, 3, 1));
  // x and y sheets: 3 hexes, boundary quads 1 (y- or x-) + 1 + 3 (z-) + 3 (z+), 10 quads crossed,
  // 8 boundary edges, 8 edges. The z sheet: 9 hexes, 12 side quads, 12 + 12 quads, 12 side edges, 16 edges.
  std::multiset<Counts> expected;
  for (int i = 0; i < 6; ++i) expected.insert({3, 8, 10, 8, 8});
  expected.insert({9, 12, 24, 12, 16});
  EXPECT_EQ(all_counts(d.diagrams), expected);
  for (const SheetDiagram& diagram : d.diagrams) {
    EXPECT_EQ(diagram.euler_characteristic(), 1);
    EXPECT_EQ(diagram.layout, DiagramLayoutKind::disk);
    expect_tutte(diagram);
  }
}

// An atomic pillow on a face of one hex: its sheet holds the 4 edges from the quad's corners to their
// copies, crosses the 2 pillow hexes, through the 4 side quads both share (each edge in two of them): 2
// vertices, 4 parallel edges, 4 two-gons, V - E + F = 2. Drawn as 4 arcs between two points, it overlaps
// nothing, so it carries no overlap warning (it used to: its largest 2-cell has fewer than 3 corners).
TEST(SheetDiagram, TheSheetOfAnAtomicPillowIsTwoPointsAndFourArcsWithoutOverlap) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 1});
  const QuadHandle face = mesh.topology().hex_quads(HexHandle(0))[0];
  (void)atomic_pillow(mesh, face);
  const Diagrams d = diagrams_of(std::move(mesh));
  ASSERT_EQ(d.diagrams.size(), 4U);
  const SheetDiagram* pillow = closed_sheet(d);
  ASSERT_NE(pillow, nullptr);
  EXPECT_EQ(counts(*pillow), (Counts{2, 0, 4, 0, 4}));
  EXPECT_EQ(pillow->topology_name(), "sphere");
  EXPECT_FALSE(pillow->layout_may_overlap);
  EXPECT_EQ(sheet_diagram_svg(*pillow).find("layout may overlap"), std::string::npos);
}

TEST(SheetDiagram, PillowSheetIsAnOctahedron) {
  // "03": the inner cube and 6 frustums. The 8 edges from inner to outer corners form one closed sheet
  // crossing the 6 frustums once each, through the 12 quads between frustums (one per inner cube edge);
  // each edge's star is 3 frustums: 8 triangles, V - E + F = 6 - 12 + 8 = 2.
  const Diagrams d = diagrams_of(make_bern_flip_side("03"));
  ASSERT_EQ(d.diagrams.size(), 4U);
  const SheetDiagram* pillow = closed_sheet(d);
  ASSERT_NE(pillow, nullptr);
  EXPECT_EQ(counts(*pillow), (Counts{6, 0, 12, 0, 8}));
  EXPECT_EQ(pillow->topology_name(), "sphere");
  EXPECT_EQ(pillow->layout, DiagramLayoutKind::closed_outer_face);
  EXPECT_FALSE(pillow->layout_may_overlap);
  EXPECT_EQ(pillow->outer_cycle.size(), 3U);
  // Hexes come by facet, x1 = 0, x1 = 1, ..., x3 = 1, then x4 = 0: the inner cube, hex 6, is not crossed.
  std::set<HexHandle> crossed;
  for (const DiagramVertex& v : pillow->vertices) crossed.insert(v.hex);
  EXPECT_EQ(crossed, (std::set<HexHandle>{HexHandle(0), HexHandle(1), HexHandle(2), HexHandle(3), HexHandle(4),
                                          HexHandle(5)}));
  expect_tutte(*pillow);
  // The three axis sheets: inner hex and 4 frustums, 4 outer boundary quads, 4 + 4 + 4 quads, 4 + 4 edges.
  for (const SheetDiagram& s : d.diagrams) {
    if (&s != &*pillow) EXPECT_EQ(counts(s), (Counts{5, 4, 12, 4, 8}));
  }
}

// A 3x3x1 grid without its centre hex (and the hex's top and bottom quads): a ring of 8 hexes.
HexMesh ring_of_eight() {
  HexMesh mesh = grid(3, 3, 1);
  const HexHandle centre(4);
  const auto quads = mesh.topology().hex_quads(centre);
  const std::vector<QuadHandle> faces(quads.begin(), quads.end());
  mesh.delete_hex(centre);
  for (QuadHandle q : faces) {
    if (mesh.topology().num_quad_hexes(q) == 0) mesh.delete_quad(q);
  }
  return mesh;
}

TEST(SheetDiagram, RingSheetIsAnAnnulusWithTheLongerLoopOutside) {
  const Diagrams d = diagrams_of(ring_of_eight());
  const auto annulus = std::find_if(d.diagrams.begin(), d.diagrams.end(),
                                    [](const SheetDiagram& s) { return s.boundary_loops.size() == 2; });
  ASSERT_NE(annulus, d.diagrams.end());
  // 8 hexes; 12 outer side quads and 4 hole quads; 8 + 8 inner quads crossed plus 16 boundary ones;
  // 12 + 4 boundary edges; 16 vertical edges: 24 - 40 + 16 = 0.
  EXPECT_EQ(counts(*annulus), (Counts{8, 16, 24, 16, 16}));
  EXPECT_EQ(annulus->topology_name(), "annulus");
  // Drawn as an annulus: the 12-vertex loop outside, the hole's 4 on an inner circle, no cell folded over
  // another, so no overlap warning.
  EXPECT_EQ(annulus->layout, DiagramLayoutKind::annulus);
  EXPECT_EQ(annulus->outer_cycle.size(), 12U);
  EXPECT_EQ(annulus->inner_cycle.size(), 4U);
  EXPECT_GT(annulus->inner_radius, 0.0);
  EXPECT_LT(annulus->inner_radius, 1.0);
  EXPECT_FALSE(annulus->layout_may_overlap);
  EXPECT_EQ(crossings(*annulus), 0);  // checked directly
  EXPECT_NE(sheet_diagram_svg(*annulus).find("<title>sheet " + std::to_string(annulus->sheet.index()) +
                                             ": annulus (euler 0, 2 boundary loops, orientable)</title>"),
            std::string::npos);
  expect_tutte(*annulus);
}

// The rockerarm's 14 annulus sheets (up to 1400 vertices) have long flaps along their outer loop, where
// the harmonic depth is below 1e-3: the angles of Tutte's embedding folded 10 of them (2 to 15 cells
// each, 101 to 1912 crossing pairs of edges). The periodic embedding on the annulus cut open
// (sheet_diagram.h) draws those 10 without a folded cell; checked here directly for all 14: no two
// segments cross, every vertex between the two circles.
TEST(SheetDiagram, EveryAnnulusOfTheRockerarmIsDrawnWithoutCrossings) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const Diagrams d = diagrams_of(read_mesh(test::shared_data() / "real" / "rockerarm.mesh").mesh);
#if defined(__SANITIZE_ADDRESS__)
  constexpr int checked = 2;  // the pairwise crossing test is some 100 times slower there
#else
  constexpr int checked = 14;
#endif
  int annuli = 0;
  for (const SheetDiagram& diagram : d.diagrams) {
    if (diagram.layout != DiagramLayoutKind::annulus) continue;
    ++annuli;
    EXPECT_FALSE(diagram.layout_may_overlap) << "sheet " << diagram.sheet.index();
    expect_annulus_layout(diagram);
    if (annuli <= checked) EXPECT_EQ(crossings(diagram), 0) << "sheet " << diagram.sheet.index();
  }
  EXPECT_EQ(annuli, 14);
}

// has_crossing_edges, on hand-made layouts: crossing diagonals, segments that only share a vertex or touch.
TEST(SheetDiagram, CrossingEdgesAreProperCrossingsOnly) {
  SheetDiagram d;
  d.vertices.resize(5);
  d.positions = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0}};
  d.edges = {{.a = 0, .b = 2}, {.a = 1, .b = 3}};  // the two diagonals of the unit square
  EXPECT_TRUE(has_crossing_edges(d));
  d.edges = {{.a = 0, .b = 1}, {.a = 1, .b = 2}, {.a = 2, .b = 3}, {.a = 3, .b = 0}, {.a = 0, .b = 2}};
  EXPECT_FALSE(has_crossing_edges(d));  // the square and one diagonal: every meeting is at a vertex
  d.edges = {{.a = 0, .b = 1}, {.a = 4, .b = 2}};  // vertex 4 lies on edge 0-1: touching is no crossing
  EXPECT_FALSE(has_crossing_edges(d));
  d.edges.clear();
  d.boundary = {{.a = 0, .b = 2}, {.a = 1, .b = 3}};  // boundary segments count as edges
  EXPECT_TRUE(has_crossing_edges(d));
}

// The grid of buckets finds what comparing every pair finds: on the rockerarm's smaller diagrams as drawn
// (no crossings) and with their vertices moved at random (crossings).
TEST(SheetDiagram, CrossingEdgesAreFoundAsComparingEveryPairFindsThem) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  Diagrams d = diagrams_of(read_mesh(test::shared_data() / "real" / "rockerarm.mesh").mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-0.05, 0.05);
  int compared = 0, crossed = 0;
  for (SheetDiagram& diagram : d.diagrams) {
    if (diagram.edges.size() + diagram.boundary.size() > 400 || diagram.layout_may_overlap) continue;
    EXPECT_EQ(crossings(diagram), 0) << "sheet " << diagram.sheet.index();
    EXPECT_FALSE(has_crossing_edges(diagram)) << "sheet " << diagram.sheet.index();
    for (Vec2& p : diagram.positions) p += Vec2(shift(random), shift(random));
    const bool found = crossings(diagram) > 0;
    EXPECT_EQ(has_crossing_edges(diagram), found) << "sheet " << diagram.sheet.index();
    ++compared;
    crossed += found;
  }
  EXPECT_GT(compared, 20);
  EXPECT_GT(crossed, 10);  // the moved layouts do cross: both answers are tested
}

// The same drawing must not depend on the directions the diagram happens to list its cells, edges and
// loops in: the rockerarm's sheet 6 (one of the 4 annuli only the periodic angles unfold), re-laid out with
// every cell's cycle reversed, every edge's and segment's ends swapped, and the loops reversed and swapped.
TEST(SheetDiagram, AnAnnulusIsDrawnAsWellWhateverItsCellsDirections) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const Diagrams d = diagrams_of(read_mesh(test::shared_data() / "real" / "rockerarm.mesh").mesh);
  ASSERT_GT(d.diagrams.size(), 6U);
  const SheetDiagram& annulus = d.diagrams[6];
  ASSERT_EQ(annulus.layout, DiagramLayoutKind::annulus);
  const auto reverse_cells = [](SheetDiagram& diagram) {
    for (DiagramFace& face : diagram.faces) {
      std::reverse(face.vertices.begin(), face.vertices.end());
      // edges[i] joins vertices[i] and vertices[i + 1]; a closed cell's last edge closes it.
      if (face.boundary_segment >= 0 || face.edges.size() < face.vertices.size()) {
        std::reverse(face.edges.begin(), face.edges.end());
      } else {
        std::reverse(face.edges.begin(), face.edges.end() - 1);
      }
    }
  };
  const auto swap_ends = [](SheetDiagram& diagram) {
    for (DiagramEdge& e : diagram.edges) std::swap(e.a, e.b);
    for (BoundarySegment& s : diagram.boundary) std::swap(s.a, s.b);
  };
  const auto reverse_loops = [](SheetDiagram& diagram) {
    for (auto& loop : diagram.boundary_loops) std::reverse(loop.begin(), loop.end());
    std::swap(diagram.boundary_loops[0], diagram.boundary_loops[1]);
  };
  for (int variant = 1; variant < 8; ++variant) {
    SheetDiagram copy = annulus;
    if (variant & 1) reverse_cells(copy);
    if (variant & 2) swap_ends(copy);
    if (variant & 4) reverse_loops(copy);
    lay_out_sheet_diagram(copy);
    EXPECT_EQ(copy.layout, DiagramLayoutKind::annulus);
    EXPECT_FALSE(copy.layout_may_overlap) << "variant " << variant;
    expect_annulus_layout(copy);
    EXPECT_EQ(crossings(copy), 0) << "variant " << variant;
  }
}

// A ring of 5 hexes glued after a quarter turn: one sheet crosses every hex twice, a Moebius band.
TEST(SheetDiagram, SelfIntersectingSheetHasTwoVerticesPerHex) {
  const int n = 5;
  const Diagrams d = diagrams_of(test::twisted_ring(n, 1, 1, 1));
  const auto twisted = std::find_if(d.diagrams.begin(), d.diagrams.end(),
                                    [](const SheetDiagram& s) { return s.self_intersecting; });
  ASSERT_NE(twisted, d.diagrams.end());
  EXPECT_EQ(counts(*twisted), (Counts{2 * n, 4 * n, 6 * n, 4 * n, 4 * n}));
  EXPECT_EQ(twisted->topology_name(), "Moebius band");
  EXPECT_TRUE(twisted->layout_may_overlap);
  EXPECT_TRUE(twisted->spread_inner_ring);  // Tutte pulls every hex vertex to the centre: each sits between
                                            // two boundary quads opposite on the circle
  std::map<HexHandle, int> per_hex;
  for (const DiagramVertex& v : twisted->vertices) {
    if (v.kind == DiagramVertexKind::hex) ++per_hex[v.hex];
  }
  EXPECT_EQ(per_hex.size(), std::size_t{n});
  for (const auto& [hex, times] : per_hex) EXPECT_EQ(times, 2);
  std::size_t self_crossings = 0;
  for (const DiagramEdge& e : twisted->edges) self_crossings += e.crossing_sheet == twisted->sheet ? 1 : 0;
  EXPECT_EQ(self_crossings, std::size_t{2 * n});  // both pairs of each cross-section quad
  const std::string svg = sheet_diagram_svg(*twisted);
  EXPECT_EQ(occurrences(svg, ">h0</text>"), 2U);
  EXPECT_NE(svg.find("Moebius band (euler 0, 1 boundary loop, non-orientable, self-intersecting); layout may overlap"),
            std::string::npos);
  expect_tutte(*twisted);
}

TEST(SheetDiagram, HalfTwistedRingHasAMoebiusSheet) {
  const Diagrams d = diagrams_of(test::twisted_ring(6, 2, 1, 2));
  const auto moebius = std::find_if(d.diagrams.begin(), d.diagrams.end(),
                                    [](const SheetDiagram& s) { return !s.orientable; });
  ASSERT_NE(moebius, d.diagrams.end());
  EXPECT_EQ(moebius->topology_name(), "Moebius band");
  EXPECT_EQ(moebius->layout, DiagramLayoutKind::longest_boundary_loop);
  EXPECT_TRUE(moebius->layout_may_overlap);
  expect_tutte(*moebius);
}

TEST(SheetDiagram, MatchesTheDualOnEveryBernFlipSide) {
  for (const std::string& name : bern_flip_side_names()) {
    SCOPED_TRACE(name);
    const Diagrams d = diagrams_of(make_bern_flip_side(name));
    for (const SheetDiagram& diagram : d.diagrams) {
      const Sheet& sheet = d.dual.sheet(diagram.sheet);
      EXPECT_EQ(diagram.euler_characteristic(), sheet.euler_characteristic);
      EXPECT_EQ(static_cast<int>(diagram.boundary_loops.size()), sheet.boundary_loops);
      EXPECT_EQ(diagram.faces.size(), sheet.edges.size());
      EXPECT_EQ(diagram.vertices.size() - diagram.num_boundary_vertices() >= sheet.hexes.size(), true);
      expect_tutte(diagram);
    }
  }
}

// ---- SVG and DOT -----------------------------------------------------------------------------------------

TEST(SheetDiagramSvg, MarksMatchTheDiagram) {
  const Diagrams d = diagrams_of(grid(3, 3, 1));
  for (const SheetDiagram& diagram : d.diagrams) {
    const std::string svg = sheet_diagram_svg(diagram);
    EXPECT_TRUE(well_formed_xml(svg));
    EXPECT_EQ(occurrences(svg, "class=\"vertex\""), diagram.num_hex_vertices());
    EXPECT_EQ(occurrences(svg, "class=\"boundary-vertex\""), diagram.num_boundary_vertices());
    EXPECT_EQ(occurrences(svg, "class=\"edge\""), diagram.edges.size());
    EXPECT_EQ(occurrences(svg, "class=\"boundary\""), diagram.boundary.size());
    EXPECT_EQ(occurrences(svg, "class=\"label\""), diagram.vertices.size());
    EXPECT_NE(svg.find("width=\"800\" height=\"600\""), std::string::npos);
    EXPECT_NE(svg.find("<title>sheet " + std::to_string(diagram.sheet.index()) + ": disk (euler 1, 1 boundary loop, orientable)"),
              std::string::npos);
    EXPECT_EQ(svg, sheet_diagram_svg(diagram));  // deterministic
  }
}

// The circles of an SVG in the order written (vertex order): centre and radius, read back from the text.
struct Marker {
  Vec2 centre;
  double radius;
};
std::vector<Marker> markers_of(const std::string& svg) {
  std::vector<Marker> markers;
  for (std::size_t at = svg.find("<circle class=\""); at != std::string::npos; at = svg.find("<circle class=\"", at + 1)) {
    const auto number = [&](const std::string& name) {
      const std::size_t start = svg.find(name + "=\"", at) + name.size() + 2;
      return std::stod(svg.substr(start, svg.find('"', start) - start));
    };
    markers.push_back({Vec2(number("cx"), number("cy")), number("r")});
  }
  return markers;
}

// A small diagram is drawn at full size (hex circles of radius 9, labels); a sheet of a real mesh (the
// rockerarm's sheet 1: 1048 vertices, a few pixels apart or less) would be covered by such markers, so they
// shrink: the markers at the two ends of at least 90 % of its edges do not touch, and the labels, which
// could not be read, are left out while every marker keeps its <title>.
TEST(SheetDiagramSvg, MarkersShrinkWhereVerticesAreClose) {
  const Diagrams small = diagrams_of(grid(3, 3, 1));
  const std::string small_svg = sheet_diagram_svg(small.diagrams[0]);
  for (std::size_t i = 0; i < small.diagrams[0].vertices.size(); ++i)
    EXPECT_EQ(markers_of(small_svg)[i].radius,
              small.diagrams[0].vertices[i].kind == DiagramVertexKind::hex ? 9.0 : 5.0);
  EXPECT_EQ(occurrences(small_svg, "class=\"label\""), small.diagrams[0].vertices.size());

  HEXDUAL_REQUIRE_SHARED_DATA();
  const Diagrams d = diagrams_of(read_mesh(test::shared_data() / "real" / "rockerarm.mesh").mesh);
  const SheetDiagram& sheet = d.diagrams[1];
  const std::string svg = sheet_diagram_svg(sheet);
  EXPECT_TRUE(well_formed_xml(svg));
  const std::vector<Marker> markers = markers_of(svg);
  ASSERT_EQ(markers.size(), sheet.vertices.size());
  std::size_t apart = 0, edges = 0;
  for (const DiagramEdge& e : sheet.edges) {
    if (e.a == e.b) continue;
    ++edges;
    const Marker &a = markers[static_cast<std::size_t>(e.a)], &b = markers[static_cast<std::size_t>(e.b)];
    apart += (a.centre - b.centre).norm() >= a.radius + b.radius;
  }
  EXPECT_GE(apart, edges * 9 / 10) << apart << " of " << edges;
  EXPECT_EQ(occurrences(svg, "class=\"label\""), 0U);
  EXPECT_EQ(occurrences(svg, "<title>hex "), sheet.num_hex_vertices());
  EXPECT_EQ(occurrences(svg, "<title>boundary quad "), sheet.num_boundary_vertices());
}

TEST(SheetDiagramSvg, LabelsNameHexesAndQuads) {
  const Diagrams d = diagrams_of(grid(1, 1, 1));
  const std::string svg = sheet_diagram_svg(d.diagrams[0]);
  EXPECT_NE(svg.find(">h0</text>"), std::string::npos);
  for (const DiagramVertex& v : d.diagrams[0].vertices) {
    if (v.kind == DiagramVertexKind::boundary_quad) {
      EXPECT_NE(svg.find(">q" + std::to_string(v.quad.index()) + "</text>"), std::string::npos);
    }
  }
  SvgOptions no_labels;
  no_labels.labels = false;
  EXPECT_EQ(occurrences(sheet_diagram_svg(d.diagrams[0], no_labels), "class=\"label\""), 0U);
}

TEST(SheetDiagramSvg, LegendListsTheCrossingSheets) {
  const Diagrams d = diagrams_of(grid(1, 1, 1));
  const SheetDiagram& diagram = d.diagrams[0];
  const std::string svg = sheet_diagram_svg(diagram);
  std::set<std::uint32_t> crossing;
  for (const DiagramEdge& e : diagram.edges) crossing.insert(e.crossing_sheet.index());
  EXPECT_EQ(crossing.size(), 2U);
  EXPECT_EQ(occurrences(svg, "class=\"legend-sheet\""), crossing.size());
  for (std::uint32_t s : crossing) {
    EXPECT_NE(svg.find("sheet " + std::to_string(s) + " (2 edges)"), std::string::npos);
    EXPECT_NE(svg.find("stroke=\"" + sheet_colour(SheetId(s)) + "\""), std::string::npos);
  }
}

TEST(SheetDiagramSvg, SheetColoursDoNotRepeat) {
  // The Cylinder has 13 crossing sheets in one legend: a cycled palette of 12 gave two sheets one colour.
  std::set<std::string> colours;
  for (std::uint32_t s = 0; s < 1000; ++s) {
    const std::string colour = sheet_colour(SheetId(s));
    ASSERT_EQ(colour.size(), 7U);
    ASSERT_EQ(colour[0], '#');
    EXPECT_EQ(colour.find_first_not_of("0123456789abcdef", 1), std::string::npos) << colour;
    EXPECT_TRUE(colours.insert(colour).second) << "sheet " << s << " repeats " << colour;
  }
}

TEST(SheetDiagramSvg, NonDiskTitleWarnsOfOverlap) {
  // The pillow's sphere and disks are planar: no warning. A layout flagged as overlapping says so.
  const Diagrams d = diagrams_of(make_bern_flip_side("03"));
  for (const SheetDiagram& diagram : d.diagrams) {
    EXPECT_EQ(sheet_diagram_svg(diagram).find("layout may overlap"), std::string::npos);
  }
  SheetDiagram annulus = d.diagrams[0];
  annulus.layout_may_overlap = true;
  EXPECT_NE(sheet_diagram_title(annulus).find("layout may overlap: sheet is not a disk"), std::string::npos);
}

TEST(SheetDiagramDot, OneLinePerEdgeAndSegment) {
  const Diagrams d = diagrams_of(grid(3, 3, 1));
  for (const SheetDiagram& diagram : d.diagrams) {
    const std::string dot = sheet_diagram_dot(diagram);
    EXPECT_EQ(dot.rfind("graph \"sheet_", 0), 0U);
    EXPECT_EQ(occurrences(dot, " -- "), diagram.edges.size() + diagram.boundary.size());
    EXPECT_EQ(occurrences(dot, "pos=\""), diagram.vertices.size());
    EXPECT_EQ(occurrences(dot, "{"), occurrences(dot, "}"));
    EXPECT_EQ(dot, sheet_diagram_dot(diagram));
  }
}

// ---- rendering with rsvg-convert -------------------------------------------------------------------------

std::filesystem::path picture_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "hexdual_sheet_diagrams";
  std::filesystem::create_directories(dir);
  return dir;
}

bool have_rsvg_convert() { return std::system("rsvg-convert --version >/dev/null 2>&1") == 0; }

// Renders the SVG text to name.png; returns the PNG's path (empty on failure).
std::filesystem::path render(const std::string& svg, const std::string& name) {
  const auto dir = picture_dir();
  const auto svg_path = dir / (name + ".svg");
  const auto png_path = dir / (name + ".png");
  std::ofstream(svg_path) << svg;
  const std::string command = "rsvg-convert -o '" + png_path.string() + "' '" + svg_path.string() + "'";
  return std::system(command.c_str()) == 0 ? png_path : std::filesystem::path{};
}

// Width and height from the IHDR chunk: 8-byte signature, length, "IHDR", then big-endian width and height.
std::array<std::uint32_t, 2> png_size(const std::filesystem::path& png) {
  std::ifstream in(png, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  if (!in || std::string(head.begin() + 12, head.begin() + 16) != "IHDR") return {0, 0};
  auto big_endian = [&](int at) {
    return (std::uint32_t{head[at]} << 24) | (std::uint32_t{head[at + 1]} << 16) | (std::uint32_t{head[at + 2]} << 8) |
           std::uint32_t{head[at + 3]};
  };
  return {big_endian(16), big_endian(20)};
}

std::string blank_svg(int width, int height) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\"><rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\" fill=\"white\"/></svg>\n";
}

void expect_rendered(const SheetDiagram& diagram, const std::string& name, const SvgOptions& options = {}) {
  const auto png = render(sheet_diagram_svg(diagram, options), name);
  ASSERT_FALSE(png.empty()) << "rsvg-convert failed on " << name;
  const auto blank = render(blank_svg(options.width + options.legend_width, options.height), name + "_blank");
  ASSERT_FALSE(blank.empty());
  EXPECT_EQ(png_size(png), (std::array<std::uint32_t, 2>{static_cast<std::uint32_t>(options.width + options.legend_width),
                                                          static_cast<std::uint32_t>(options.height)}));
  EXPECT_GT(std::filesystem::file_size(png), 5 * std::filesystem::file_size(blank)) << name << " looks blank";
}

TEST(SheetDiagramPng, RendersTheSingleHexGridAndPillowSheets) {
  if (!have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is absent (Debian package librsvg2-bin)";
  const Diagrams cube = diagrams_of(grid(1, 1, 1));
  for (const SheetDiagram& diagram : cube.diagrams) {
    expect_rendered(diagram, "single_hex_sheet_" + std::to_string(diagram.sheet.index()));
  }
  const Diagrams block = diagrams_of(grid(3, 3, 1));
  for (const SheetDiagram& diagram : block.diagrams) {
    expect_rendered(diagram, "grid_3x3x1_sheet_" + std::to_string(diagram.sheet.index()));
  }
  for (const SheetDiagram& diagram : diagrams_of(ring_of_eight()).diagrams) {
    if (diagram.boundary_loops.size() == 2) expect_rendered(diagram, "ring_of_eight_annulus");
  }
  for (const SheetDiagram& diagram : diagrams_of(test::twisted_ring(5, 1, 1, 1)).diagrams) {
    if (diagram.self_intersecting) expect_rendered(diagram, "quarter_twisted_ring_sheet");
  }
  const Diagrams pillow = diagrams_of(make_bern_flip_side("03"));
  for (const SheetDiagram& diagram : pillow.diagrams) {
    expect_rendered(diagram, "bern_03_sheet_" + std::to_string(diagram.sheet.index()));
  }
  SvgOptions small;
  small.width = 300;
  small.height = 320;
  small.legend_width = 150;
  expect_rendered(pillow.diagrams[0], "bern_03_small", small);
}

}  // namespace
}  // namespace hexdual
