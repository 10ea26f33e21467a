// Sheets and chords: counts and surface topology worked out by hand for grids, one hex, the 7-hex
// pillow, the atomic pillow and twisted rings; real meshes against an independent count from corner lists.
#include "hexdual/dual/hex_dual.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>

#include "dual/dual_test_meshes.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/io/mesh_io.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::grid;

/// The axis (0, 1, 2) an edge of an axis-aligned grid runs along.
int axis_of(const HexMesh& mesh, EdgeHandle e) {
  const auto ends = mesh.topology().edge_vertices(e);
  const Vec3 d = mesh.position(ends[1]) - mesh.position(ends[0]);
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  return axis;
}

/// Every edge and quad maps back to the sheet or chord that lists it, and ids follow smallest handles.
void expect_consistent(const HexTopology& t, const HexDual& dual) {
  for (std::size_t i = 0; i < dual.sheets().size(); ++i) {
    const Sheet& s = dual.sheets()[i];
    EXPECT_EQ(s.id.index(), i);
    ASSERT_FALSE(s.edges.empty());
    EXPECT_TRUE(std::is_sorted(s.edges.begin(), s.edges.end()));
    if (i > 0) {
      EXPECT_LT(dual.sheets()[i - 1].edges.front(), s.edges.front());
    }
    for (EdgeHandle e : s.edges) EXPECT_EQ(dual.sheet_of(e), s.id);
  }
  QuadHandle previous_smallest;
  for (std::size_t i = 0; i < dual.chords().size(); ++i) {
    const Chord& c = dual.chords()[i];
    EXPECT_EQ(c.id.index(), i);
    const QuadHandle smallest = *std::min_element(c.quads.begin(), c.quads.end());
    if (i > 0) {
      EXPECT_LT(previous_smallest, smallest);
    }
    previous_smallest = smallest;
    EXPECT_EQ(c.hexes.size(), c.closed ? c.quads.size() : c.quads.size() - 1);
    for (std::size_t k = 0; k < c.hexes.size(); ++k) {
      EXPECT_GE(t.local_face(c.hexes[k], c.quads[k]), 0);
      EXPECT_EQ(t.opposite_quad(c.hexes[k], c.quads[k]), c.quads[(k + 1) % c.quads.size()]);
    }
    if (!c.closed) {
      EXPECT_TRUE(t.is_boundary(c.quads.front()));
      EXPECT_TRUE(t.is_boundary(c.quads.back()));
      EXPECT_LT(c.quads.front(), c.quads.back());
    } else {
      EXPECT_EQ(c.quads.front(), smallest);
    }
    for (QuadHandle q : c.quads) EXPECT_EQ(dual.chord_of(q), c.id);
  }
  std::size_t edges_in_sheets = 0;
  for (const Sheet& s : dual.sheets()) edges_in_sheets += s.edges.size();
  EXPECT_EQ(edges_in_sheets, t.num_edges());
}

TEST(HexDual, GridSheetsAreDiscsAndChordsRunStraight) {
  const int n[3] = {3, 4, 5};
  const HexMesh mesh = grid(n[0], n[1], n[2]);
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  expect_consistent(t, dual);
  ASSERT_EQ(dual.sheets().size(), 3u + 4u + 5u);
  ASSERT_EQ(dual.chords().size(), std::size_t{3 * 4 + 4 * 5 + 5 * 3});
  int per_axis[3] = {0, 0, 0};
  for (const Sheet& s : dual.sheets()) {
    const int a = axis_of(mesh, s.edges.front());
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    ++per_axis[a];
    // A sheet across axis a: (n_b + 1)(n_c + 1) edges, n_b n_c hexes, a disc.
    EXPECT_EQ(s.edges.size(), std::size_t((n[b] + 1) * (n[c] + 1)));
    EXPECT_EQ(s.hexes.size(), std::size_t(n[b] * n[c]));
    for (EdgeHandle e : s.edges) EXPECT_EQ(axis_of(mesh, e), a);
    EXPECT_TRUE(s.meets_boundary);
    EXPECT_FALSE(s.self_intersecting);
    EXPECT_FALSE(s.self_touching);
    EXPECT_EQ(s.euler_characteristic, 1);
    EXPECT_EQ(s.boundary_loops, 1);
    EXPECT_TRUE(s.orientable);
  }
  EXPECT_EQ(per_axis[0], 3);
  EXPECT_EQ(per_axis[1], 4);
  EXPECT_EQ(per_axis[2], 5);
  std::map<std::size_t, int> lengths;
  for (const Chord& c : dual.chords()) {
    EXPECT_FALSE(c.closed);
    EXPECT_FALSE(c.self_intersecting);
    EXPECT_NE(c.sheets[0], c.sheets[1]);
    ++lengths[c.hexes.size()];
  }
  // Chords along x have n_x hexes and there are n_y n_z of them, and so on.
  EXPECT_EQ(lengths, (std::map<std::size_t, int>{{3, 20}, {4, 15}, {5, 12}}));
}

TEST(HexDual, OneHexHasThreeDiscSheets) {
  const HexMesh mesh = test::unit_cube();
  const HexDual dual = HexDual::build(mesh.topology());
  expect_consistent(mesh.topology(), dual);
  ASSERT_EQ(dual.sheets().size(), 3u);
  ASSERT_EQ(dual.chords().size(), 3u);
  for (const Sheet& s : dual.sheets()) {
    EXPECT_EQ(s.hexes.size(), 1u);
    EXPECT_EQ(s.edges.size(), 4u);
    EXPECT_EQ(s.quads.size(), 4u);
    // V = 1 hex + 4 boundary quads, E = 4 quads + 4 boundary edges, F = 4 edges.
    EXPECT_EQ(s.euler_characteristic, 5 - 8 + 4);
    EXPECT_EQ(s.boundary_loops, 1);
    EXPECT_TRUE(s.orientable);
  }
  for (const Chord& c : dual.chords()) {
    EXPECT_EQ(c.quads.size(), 2u);
    EXPECT_EQ(c.hexes.size(), 1u);
  }
}

TEST(HexDual, GridCrossingsPairSheetsOfDifferentAxesOnce) {
  const HexMesh mesh = grid(2, 3, 4);
  const HexDual dual = HexDual::build(mesh.topology());
  const auto crossings = dual.crossings();
  // Every pair of sheets of different axes: 2*3 + 3*4 + 4*2 pairs, each along exactly one chord.
  ASSERT_EQ(crossings.size(), std::size_t{2 * 3 + 3 * 4 + 4 * 2});
  for (const SheetCrossing& x : crossings) {
    EXPECT_LT(x.first, x.second);
    EXPECT_EQ(x.chords.size(), 1u);
    EXPECT_NE(axis_of(mesh, dual.sheet(x.first).edges.front()), axis_of(mesh, dual.sheet(x.second).edges.front()));
    const Chord& c = dual.chord(x.chords[0]);
    EXPECT_EQ(c.sheets[0], x.first);
    EXPECT_EQ(c.sheets[1], x.second);
  }
  EXPECT_TRUE(std::is_sorted(crossings.begin(), crossings.end(), [](const SheetCrossing& a, const SheetCrossing& b) {
    return std::pair(a.first, a.second) < std::pair(b.first, b.second);
  }));
}

TEST(HexDual, SevenHexPillowHasAClosedSphereSheet) {
  const HexMesh mesh = make_bern_flip_side("03");
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  expect_consistent(t, dual);
  // One sheet per axis of the 4-cube; axis 4's edges are all interior.
  ASSERT_EQ(dual.sheets().size(), 4u);
  int closed = 0;
  for (const Sheet& s : dual.sheets()) {
    EXPECT_TRUE(s.orientable);
    EXPECT_FALSE(s.self_intersecting);
    if (!s.closed()) {
      EXPECT_EQ(s.boundary_loops, 1);
      EXPECT_EQ(s.euler_characteristic, 1);
      continue;
    }
    ++closed;
    // The pillow sheet: the 8 axis-4 edges, the 6 outer hexes, the 12 interior quads holding axis-4 edges.
    EXPECT_EQ(s.edges.size(), 8u);
    EXPECT_EQ(s.hexes.size(), 6u);
    EXPECT_EQ(s.quads.size(), 12u);
    EXPECT_EQ(s.euler_characteristic, 6 - 12 + 8);
    EXPECT_EQ(s.boundary_loops, 0);
  }
  EXPECT_EQ(closed, 1);
  ASSERT_EQ(dual.chords().size(), 6u);
  int open = 0;
  for (const Chord& c : dual.chords()) {
    EXPECT_FALSE(c.self_intersecting);
    if (c.closed) {
      EXPECT_EQ(c.hexes.size(), 4u);  // a ring around one axis through the 4 facets of the two others
    } else {
      ++open;
      EXPECT_EQ(c.hexes.size(), 3u);  // outer boundary, a facet, the inner hex, the opposite facet
    }
  }
  EXPECT_EQ(open, 3);
}

TEST(HexDual, BernFlipSidesHaveNoSelfIntersectingSheet) {
  // A facet x_i = c of the 4-cube is crossed by the sheets of the 3 other axes, and edges of different
  // axes are never linked, so no side's sheet can cross a hex twice.
  for (const std::string& name : bern_flip_side_names()) {
    const HexMesh mesh = make_bern_flip_side(name);
    const HexDual dual = HexDual::build(mesh.topology());
    expect_consistent(mesh.topology(), dual);
    for (const Sheet& s : dual.sheets()) EXPECT_FALSE(s.self_intersecting) << name;
    for (const Chord& c : dual.chords()) EXPECT_FALSE(c.self_intersecting) << name;
  }
}

TEST(HexDual, AtomicPillowSheetIsASphereThroughTwoHexes) {
  const test::PillowMesh s = test::pillow_mesh();
  const HexTopology& t = s.mesh.topology();
  const HexDual dual = HexDual::build(t);
  expect_consistent(t, dual);
  // The cube's 3 sheets (the two horizontal ones run on into the pillow) and the pillow sheet.
  ASSERT_EQ(dual.sheets().size(), 4u);
  const Sheet& pillow = dual.sheet(dual.sheet_of(s.up[0]));
  EXPECT_THAT(pillow.edges, testing::ElementsAreArray(s.up));
  EXPECT_THAT(pillow.hexes, testing::ElementsAre(s.p1, s.p2));
  EXPECT_TRUE(pillow.closed());
  EXPECT_EQ(pillow.boundary_loops, 0);
  // V = 2 (P1, P2), E = 4 side quads, F = 4 edges.
  EXPECT_EQ(pillow.euler_characteristic, 2);
  EXPECT_TRUE(pillow.orientable);
  EXPECT_FALSE(pillow.self_intersecting);
  EXPECT_FALSE(pillow.self_touching);
  // Chords: the cube's vertical one runs on through Q1, P1, the pillow top, P2 and Q2; two closed rings
  // of two quads through P1 and P2; the cube's two horizontal ones.
  ASSERT_EQ(dual.chords().size(), 5u);
  const Chord& vertical = dual.chord(dual.chord_of(s.q1));
  EXPECT_FALSE(vertical.closed);
  EXPECT_EQ(vertical.hexes.size(), 3u);
  EXPECT_EQ(dual.chord_of(s.q2), vertical.id);
  int closed = 0;
  for (const Chord& c : dual.chords())
    if (c.closed) {
      ++closed;
      EXPECT_EQ(c.quads.size(), 2u);
      EXPECT_EQ(c.hexes.size(), 2u);
    }
  EXPECT_EQ(closed, 2);
}

// A ring of N stations of 2 x 1 hexes, glued after a half turn: the sheet across the height is a Moebius
// band, the sheet across the width an annulus going round twice.
TEST(HexDual, HalfTwistedRingHasAMoebiusSheet) {
  const int n = 6;
  const HexMesh mesh = test::twisted_ring(n, 2, 1, 2);
  const HexTopology& t = mesh.topology();
  ASSERT_EQ(t.num_hexes(), std::size_t{2 * n});
  const HexDual dual = HexDual::build(t);
  expect_consistent(t, dual);
  // N cross-section discs, the Moebius band, the annulus.
  ASSERT_EQ(dual.sheets().size(), std::size_t{n + 2});
  int discs = 0;
  int moebius = 0;
  int annuli = 0;
  for (const Sheet& s : dual.sheets()) {
    EXPECT_FALSE(s.self_intersecting);
    EXPECT_TRUE(s.meets_boundary);
    if (s.edges.size() == 6) {
      // A cross-section: 6 edges along the ring, 2 hexes; V = 2 + 6, E = 7 + 6, F = 6.
      ++discs;
      EXPECT_EQ(s.euler_characteristic, 1);
      EXPECT_EQ(s.boundary_loops, 1);
      EXPECT_TRUE(s.orientable);
    } else if (s.edges.size() == 3 * n) {
      // Across the height: 3 edges a station; V = 2N hexes + 2N side quads, E = 5N quads + 2N boundary
      // edges, F = 3N: 0, one boundary curve, one-sided.
      ++moebius;
      EXPECT_EQ(s.hexes.size(), std::size_t{2 * n});
      EXPECT_EQ(s.euler_characteristic, 0);
      EXPECT_EQ(s.boundary_loops, 1);
      EXPECT_FALSE(s.orientable);
    } else {
      // Across the width: 4 edges a station; V = 2N + 4N, E = 6N + 4N, F = 4N: an annulus.
      ++annuli;
      EXPECT_EQ(s.edges.size(), std::size_t{4 * n});
      EXPECT_EQ(s.euler_characteristic, 0);
      EXPECT_EQ(s.boundary_loops, 2);
      EXPECT_TRUE(s.orientable);
    }
  }
  EXPECT_EQ(discs, n);
  EXPECT_EQ(moebius, 1);
  EXPECT_EQ(annuli, 1);
  // Chords: one closed ring through all 2N hexes (the two columns swap), N across the width, 2N across
  // the height.
  ASSERT_EQ(dual.chords().size(), std::size_t{3 * n + 1});
  int closed = 0;
  for (const Chord& c : dual.chords()) {
    EXPECT_FALSE(c.self_intersecting);
    if (c.closed) {
      ++closed;
      EXPECT_EQ(c.hexes.size(), std::size_t{2 * n});
    }
  }
  EXPECT_EQ(closed, 1);
}

// A ring of N single hexes glued after a quarter turn: the two sheets across the ring become one, which
// crosses every hex in two directions. Its sheet diagram: V = 2N + 4N side quads, E = 4N side quads + 2N
// (both pairs of each cross-section quad) + 4N boundary edges, F = 4N, so 0; its boundary runs along the
// 4 sides in turn, one curve. A surface with Euler characteristic 0 and one boundary curve is a Moebius
// band, so it must come out non-orientable.
TEST(HexDual, QuarterTwistedRingHasASelfIntersectingSheet) {
  const int n = 5;
  const HexMesh mesh = test::twisted_ring(n, 1, 1, 1);
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  expect_consistent(t, dual);
  ASSERT_EQ(dual.sheets().size(), std::size_t{n + 1});
  const Sheet* crossing = nullptr;
  for (const Sheet& s : dual.sheets()) {
    if (s.edges.size() == 4) {
      EXPECT_FALSE(s.self_intersecting);
      EXPECT_EQ(s.euler_characteristic, 1);
      continue;
    }
    crossing = &s;
  }
  ASSERT_NE(crossing, nullptr);
  EXPECT_EQ(crossing->edges.size(), std::size_t{4 * n});
  EXPECT_EQ(crossing->hexes.size(), std::size_t{n});
  EXPECT_TRUE(crossing->self_intersecting);
  EXPECT_TRUE(crossing->self_touching);
  EXPECT_EQ(crossing->euler_characteristic, 0);
  EXPECT_EQ(crossing->boundary_loops, 1);
  EXPECT_FALSE(crossing->orientable);
  // The ring chord lies on that sheet twice; the 2N chords across are open, of one hex.
  ASSERT_EQ(dual.chords().size(), std::size_t{2 * n + 1});
  int rings = 0;
  for (const Chord& c : dual.chords()) {
    if (!c.closed) {
      EXPECT_EQ(c.hexes.size(), 1u);
      continue;
    }
    ++rings;
    EXPECT_EQ(c.hexes.size(), std::size_t{n});
    EXPECT_FALSE(c.self_intersecting);
    EXPECT_EQ(c.sheets[0], crossing->id);
    EXPECT_EQ(c.sheets[1], crossing->id);
  }
  EXPECT_EQ(rings, 1);
  int self_crossings = 0;
  for (const SheetCrossing& x : dual.crossings())
    if (x.first == x.second) {
      ++self_crossings;
      EXPECT_EQ(x.first, crossing->id);
      EXPECT_EQ(x.chords.size(), 1u);
    }
  EXPECT_EQ(self_crossings, 1);
}

TEST(HexDual, UntwistedRingHasAnnulusSheets) {
  const int n = 4;
  const HexMesh mesh = test::twisted_ring(n, 1, 1, 0);
  const HexDual dual = HexDual::build(mesh.topology());
  expect_consistent(mesh.topology(), dual);
  ASSERT_EQ(dual.sheets().size(), std::size_t{n + 2});
  int annuli = 0;
  for (const Sheet& s : dual.sheets()) {
    EXPECT_TRUE(s.orientable);
    EXPECT_FALSE(s.self_intersecting);
    if (s.edges.size() == 2 * n) {
      ++annuli;
      EXPECT_EQ(s.euler_characteristic, 0);
      EXPECT_EQ(s.boundary_loops, 2);
    }
  }
  EXPECT_EQ(annuli, 2);
}

// ---- real meshes against an independent count --------------------------------------------------------

/// Union-find over dense keys.
struct KeyUnionFind {
  std::vector<std::size_t> parent;
  std::size_t add() {
    parent.push_back(parent.size());
    return parent.size() - 1;
  }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::size_t classes() {
    std::size_t count = 0;
    for (std::size_t i = 0; i < parent.size(); ++i) count += find(i) == i;
    return count;
  }
};

/// Sheets and chords counted from the hexes' corner lists alone: edges keyed by sorted vertex pairs, faces
/// by sorted vertex quadruples; a hex links its 4 parallel edges in each direction and its opposite faces.
/// Also the crossings: per hex, how many distinct edge classes its 3 directions are in (3 unless a sheet
/// passes through it twice), and per face, how many distinct classes its 2 pairs of opposite sides are in.
struct CornerCounts {
  std::size_t sheets = 0, chords = 0, hex_crossings = 0, quad_crossings = 0;
};

CornerCounts count_from_corners(const HexTopology& t) {
  std::map<std::array<std::uint32_t, 2>, std::size_t> edge_key;
  std::map<std::array<std::uint32_t, 4>, std::size_t> face_key;
  std::map<std::array<std::uint32_t, 4>, std::array<std::size_t, 4>> face_sides;  // sorted corners -> side edges
  std::vector<std::array<std::size_t, 3>> hex_directions;
  KeyUnionFind edges;
  KeyUnionFind faces;
  static constexpr int parallel[3][4] = {{0, 2, 4, 6}, {1, 3, 5, 7}, {8, 9, 10, 11}};
  const auto edge_of = [&](VertexHandle a, VertexHandle b) {
    std::array<std::uint32_t, 2> key{a.index(), b.index()};
    std::sort(key.begin(), key.end());
    auto [it, inserted] = edge_key.try_emplace(key, 0);
    if (inserted) it->second = edges.add();
    return it->second;
  };
  for (HexHandle h : t.hexes()) {
    const auto c = t.hex_vertices(h);
    std::array<std::size_t, 12> e{};
    for (int i = 0; i < 12; ++i) e[i] = edge_of(c[reference_hex::edge_corners[i][0]], c[reference_hex::edge_corners[i][1]]);
    for (const auto& direction : parallel)
      for (int k = 1; k < 4; ++k) edges.unite(e[direction[0]], e[direction[k]]);
    hex_directions.push_back({e[parallel[0][0]], e[parallel[1][0]], e[parallel[2][0]]});
    std::array<std::size_t, 6> f{};
    for (int i = 0; i < 6; ++i) {
      std::array<VertexHandle, 4> cycle{};
      for (int k = 0; k < 4; ++k) cycle[k] = c[reference_hex::face_corners[i][k]];
      std::array<std::uint32_t, 4> key{};
      for (int k = 0; k < 4; ++k) key[k] = cycle[k].index();
      std::sort(key.begin(), key.end());
      auto [it, inserted] = face_key.try_emplace(key, 0);
      if (inserted) {
        it->second = faces.add();
        face_sides[key] = {edge_of(cycle[0], cycle[1]), edge_of(cycle[2], cycle[3]), edge_of(cycle[1], cycle[2]),
                           edge_of(cycle[3], cycle[0])};
      }
      f[i] = it->second;
    }
    for (int i = 0; i < 6; i += 2) faces.unite(f[i], f[i + 1]);
  }
  CornerCounts counts{edges.classes(), faces.classes(), 0, 0};
  for (const auto& d : hex_directions)
    counts.hex_crossings += std::set<std::size_t>{edges.find(d[0]), edges.find(d[1]), edges.find(d[2])}.size();
  for (const auto& [key, sides] : face_sides)
    counts.quad_crossings += edges.find(sides[0]) == edges.find(sides[2]) ? 1 : 2;
  return counts;
}

TEST(HexDual, RealMeshesMatchAnIndependentCount) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  for (const char* name : {"beam-hex.vtk", "fichera.vtk", "Cylinder.ovm", "ellipsoid.mesh", "rockerarm.mesh"}) {
    const auto path = test::shared_data() / "real" / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const HexMesh mesh = read_mesh(path).mesh;
    const HexTopology& t = mesh.topology();
    const HexDual dual = HexDual::build(t);
    const CornerCounts expected = count_from_corners(t);
    EXPECT_EQ(dual.sheets().size(), expected.sheets) << name;
    EXPECT_EQ(dual.chords().size(), expected.chords) << name;
    expect_consistent(t, dual);
    // A sheet lists each hex (quad) it crosses once: each hex is crossed by as many sheets as its 3
    // directions have classes (3 unless a sheet passes through it twice), each quad by its sides' classes.
    std::size_t crossings = 0;
    std::size_t quad_crossings = 0;
    for (const Sheet& s : dual.sheets()) {
      crossings += s.hexes.size();
      quad_crossings += s.quads.size();
    }
    EXPECT_EQ(crossings, expected.hex_crossings) << name;
    EXPECT_EQ(quad_crossings, expected.quad_crossings) << name;
    EXPECT_LE(crossings, 3 * t.num_hexes()) << name;
    EXPECT_LE(quad_crossings, 2 * t.num_quads()) << name;
  }
}

// A built dual keeps its lists in an arena it owns; copies (of the dual, of a sheet, of a chord) hold their
// own lists and outlive it, and assignment over a built dual leaves a dual equal to its source. Under
// AddressSanitizer a list left in a freed arena would be reported here.
TEST(HexDual, CopiesOutliveTheBuiltDual) {
  const HexMesh mesh = grid(3, 2, 2);
  std::optional<HexDual> built = HexDual::build(mesh.topology());
  const HexDual copy = *built;
  const Sheet sheet = built->sheet(SheetId(0));
  const Chord chord = built->chord(ChordId(0));
  built.reset();
  const HexDual again = HexDual::build(mesh.topology());
  EXPECT_TRUE(copy == again);
  EXPECT_EQ(sheet, again.sheet(SheetId(0)));
  EXPECT_EQ(chord, again.chord(ChordId(0)));
  EXPECT_FALSE(sheet.edges.empty());
}

TEST(HexDual, AssignmentOverABuiltDual) {
  const HexMesh small = grid(1, 1, 1);
  const HexMesh large = grid(3, 3, 3);
  HexDual a = HexDual::build(small.topology());
  HexDual b = HexDual::build(large.topology());
  a = b;                                      // copy over a built dual
  b = HexDual::build(small.topology());       // move over a built dual
  EXPECT_TRUE(a == HexDual::build(large.topology()));
  EXPECT_TRUE(b == HexDual::build(small.topology()));
  HexDual c = std::move(a);
  EXPECT_TRUE(c == HexDual::build(large.topology()));
  EXPECT_EQ(c.num_sheets(), 9u);  // n1 + n2 + n3
  EXPECT_EQ(b.num_chords(), 3u);  // one hex
}

TEST(HexDual, ASheetOrChordThatDoesNotExistIsNamed) {
  const HexDual dual = HexDual::build(make_grid({}).topology());
  try {
    (void)dual.sheet(SheetId());
    ADD_FAILURE() << "an invalid sheet was read";
  } catch (const std::out_of_range& error) {
    EXPECT_EQ(std::string(error.what()), "HexDual::sheet: sheet 4294967295 does not exist (the dual has 3)");
  }
  EXPECT_THROW((void)dual.chord(ChordId(3)), std::out_of_range);
}

}  // namespace
}  // namespace hexdual
