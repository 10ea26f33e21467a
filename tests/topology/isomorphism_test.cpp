#include "hexdual/topology/isomorphism.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <numeric>
#include <random>
#include <set>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {
namespace {

// ---- an independent check of a returned map: every incidence, through the map -------------------------

template <class H>
void expect_bijection(const HexTopology& b, const std::vector<H>& map, HandleRange<H, HexTopology> live_a) {
  std::set<std::uint32_t> images;
  for (H x : live_a) {
    ASSERT_LT(x.index(), map.size());
    ASSERT_TRUE(b.is_alive(map[x.index()]));
    EXPECT_TRUE(images.insert(map[x.index()].index()).second);
  }
}

std::set<std::uint32_t> vertex_set(std::span<const VertexHandle> vs, const IsomorphismMap* m = nullptr) {
  std::set<std::uint32_t> out;
  for (VertexHandle v : vs) out.insert(m ? (*m)(v).index() : v.index());
  return out;
}

void expect_map_correct(const HexTopology& a, const HexTopology& b, const IsomorphismMap& m) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_edges(), b.num_edges());
  ASSERT_EQ(a.num_quads(), b.num_quads());
  ASSERT_EQ(a.num_hexes(), b.num_hexes());
  expect_bijection(b, m.vertices, a.vertices());
  expect_bijection(b, m.edges, a.edges());
  expect_bijection(b, m.quads, a.quads());
  expect_bijection(b, m.hexes, a.hexes());
  for (EdgeHandle e : a.edges()) EXPECT_EQ(vertex_set(a.edge_vertices(e), &m), vertex_set(b.edge_vertices(m(e))));
  for (QuadHandle q : a.quads()) {
    const QuadHandle q2 = m(q);
    std::array<VertexHandle, 4> image;
    for (int i = 0; i < 4; ++i) image[i] = m(a.quad_vertex(q, i));
    const auto cycle = b.quad_vertices(q2);
    EXPECT_TRUE(same_cycle(std::span<const VertexHandle, 4>(cycle), image));
    for (int i = 0; i < 4; ++i) {
      const EdgeHandle e2 = m(a.quad_edges(q)[i]);
      EXPECT_GE(b.local_edge(q2, e2), 0);
      EXPECT_EQ(vertex_set(b.edge_vertices(e2)), (std::set<std::uint32_t>{image[i].index(), image[(i + 1) % 4].index()}));
    }
    std::set<std::uint32_t> hexes_a;
    for (HexHandle h : a.quad_hexes(q))
      if (h.is_valid()) hexes_a.insert(m(h).index());
    std::set<std::uint32_t> hexes_b;
    for (HexHandle h : b.quad_hexes(q2))
      if (h.is_valid()) hexes_b.insert(h.index());
    EXPECT_EQ(hexes_a, hexes_b);
  }
  for (HexHandle h : a.hexes()) {
    const HexHandle h2 = m(h);
    for (int f = 0; f < 6; ++f) {
      const int f2 = b.local_face(h2, m(a.hex_quads(h)[f]));
      ASSERT_GE(f2, 0);
      const auto face_a = hex_face_vertices(a, h, f);
      const auto face_b = hex_face_vertices(b, h2, f2);
      EXPECT_EQ(vertex_set(face_a, &m), vertex_set(face_b));
    }
  }
}

// ---- renumbered copies ----------------------------------------------------------------------------------

HexMeshSource source_of(const HexMesh& mesh) {
  HexMeshSource source;
  for (VertexHandle v : mesh.topology().vertices()) source.points.push_back(mesh.position(v));
  for (HexHandle h : mesh.topology().hexes()) {
    std::array<std::uint32_t, 8> corners{};
    for (int c = 0; c < 8; ++c) corners[c] = mesh.topology().hex_vertices(h)[c].index();
    source.hexes.push_back(corners);
  }
  return source;
}

// The mesh with its points and hexes shuffled and each hex's corners re-listed by symmetry pick(h).
template <class Pick>
HexMesh renumbered(const HexMesh& mesh, std::uint64_t seed, Pick pick) {
  const HexMeshSource source = source_of(mesh);
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> point_of(source.points.size());
  std::iota(point_of.begin(), point_of.end(), 0U);
  std::shuffle(point_of.begin(), point_of.end(), rng);
  std::vector<std::size_t> hex_order(source.hexes.size());
  std::iota(hex_order.begin(), hex_order.end(), std::size_t{0});
  std::shuffle(hex_order.begin(), hex_order.end(), rng);
  HexMeshSource copy;
  copy.points.resize(source.points.size());
  for (std::size_t i = 0; i < source.points.size(); ++i) copy.points[point_of[i]] = source.points[i];
  for (std::size_t k = 0; k < hex_order.size(); ++k) {
    const CubeSymmetry& s = cube_symmetries()[pick(k, rng)];
    const auto& old = source.hexes[hex_order[k]];
    std::array<std::uint32_t, 8> corners{};
    for (int c = 0; c < 8; ++c) corners[c] = point_of[old[s.corner[c]]];
    copy.hexes.push_back(corners);
  }
  BuildResult built = build_hex_mesh(copy);
  EXPECT_TRUE(built.findings.empty());
  return std::move(built.mesh);
}

HexMesh rotated_copy(const HexMesh& mesh, std::uint64_t seed) {
  return renumbered(mesh, seed, [](std::size_t, std::mt19937_64& rng) { return static_cast<int>(rng() % 24); });
}

HexMesh any_symmetry_copy(const HexMesh& mesh, std::uint64_t seed) {
  return renumbered(mesh, seed, [](std::size_t, std::mt19937_64& rng) { return static_cast<int>(rng() % 48); });
}

HexMesh grid(int nx, int ny, int nz) {
  GridOptions options;
  options.nx = nx;
  options.ny = ny;
  options.nz = nz;
  return make_grid(options);
}

VertexHandle grid_vertex(const HexMesh& mesh, double x, double y, double z) {
  for (VertexHandle v : mesh.topology().vertices())
    if ((mesh.position(v) - Vec3(x, y, z)).norm() < 1e-12) return v;
  return {};
}

// ---- the cube group -------------------------------------------------------------------------------------

TEST(CubeSymmetries, FortyEightDistinctMapsOfCornersAndFaces) {
  const auto all = cube_symmetries();
  std::set<std::array<std::int8_t, 8>> distinct;
  for (int i = 0; i < 48; ++i) {
    const CubeSymmetry& s = all[i];
    EXPECT_EQ(s.proper, i < 24);
    distinct.insert(s.corner);
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        EXPECT_EQ(reference_hex::corners_adjacent(a, b), reference_hex::corners_adjacent(s.corner[a], s.corner[b]));
    for (int f = 0; f < 6; ++f) {
      std::set<int> image;
      for (int c : reference_hex::face_corners[f]) image.insert(s.corner[c]);
      const auto& target = reference_hex::face_corners[s.face[f]];
      EXPECT_EQ(image, (std::set<int>(target.begin(), target.end())));
    }
  }
  EXPECT_EQ(distinct.size(), 48u);
  for (int c = 0; c < 8; ++c) EXPECT_EQ(all[0].corner[c], c);
}

// ---- grids ----------------------------------------------------------------------------------------------

TEST(Isomorphism, GridIsIsomorphicToItself) {
  const HexMesh mesh = grid(3, 3, 3);
  const auto map = find_isomorphism(mesh.topology(), mesh.topology());
  ASSERT_TRUE(map);
  expect_map_correct(mesh.topology(), mesh.topology(), *map);
  EXPECT_TRUE(is_isomorphism(mesh.topology(), mesh.topology(), *map));
}

TEST(Isomorphism, GridIsIsomorphicToARenumberedRotatedCopy) {
  const HexMesh mesh = grid(4, 3, 2);
  const HexMesh copy = rotated_copy(mesh, 7);
  for (bool orientation : {false, true}) {
    IsomorphismOptions options;
    options.preserve_orientation = orientation;
    const auto map = find_isomorphism(mesh.topology(), copy.topology(), options);
    ASSERT_TRUE(map) << "preserve_orientation " << orientation;
    expect_map_correct(mesh.topology(), copy.topology(), *map);
    const auto back = find_isomorphism(copy.topology(), mesh.topology(), options);
    ASSERT_TRUE(back);
    expect_map_correct(copy.topology(), mesh.topology(), *back);
  }
}

TEST(Isomorphism, ReflectedCornerListsAreIsomorphicOnlyWithoutOrientation) {
  const HexMesh mesh = grid(3, 2, 2);
  const HexMesh mixed = any_symmetry_copy(mesh, 11);
  const auto map = find_isomorphism(mesh.topology(), mixed.topology());
  ASSERT_TRUE(map);
  expect_map_correct(mesh.topology(), mixed.topology(), *map);
  // One hex listed mirrored, the rest rotated: no orientation-preserving map exists.
  const HexMesh one_mirrored = renumbered(mesh, 5, [](std::size_t k, std::mt19937_64& rng) {
    return k == 0 ? 24 + static_cast<int>(rng() % 24) : static_cast<int>(rng() % 24);
  });
  IsomorphismOptions oriented;
  oriented.preserve_orientation = true;
  EXPECT_TRUE(find_isomorphism(mesh.topology(), one_mirrored.topology()));
  EXPECT_FALSE(find_isomorphism(mesh.topology(), one_mirrored.topology(), oriented));
}

TEST(Isomorphism, FixedVerticesRestrictTheMap) {
  const HexMesh a = grid(2, 3, 4);
  const HexMesh b = grid(3, 2, 4);
  ASSERT_TRUE(find_isomorphism(a.topology(), b.topology()));
  // A corner of a's block cannot go to a vertex in the middle of an edge of b's block.
  IsomorphismOptions corner_to_edge;
  corner_to_edge.fixed_vertices = {{grid_vertex(a, 2, 0, 0), grid_vertex(b, 2, 0, 0)}};
  EXPECT_FALSE(find_isomorphism(a.topology(), b.topology(), corner_to_edge));
  // Swapping x and y is allowed once the corners say so.
  IsomorphismOptions swap;
  swap.fixed_vertices = {{grid_vertex(a, 0, 0, 0), grid_vertex(b, 0, 0, 0)},
                         {grid_vertex(a, 2, 0, 0), grid_vertex(b, 0, 2, 0)},
                         {grid_vertex(a, 0, 3, 4), grid_vertex(b, 3, 0, 4)}};
  const auto map = find_isomorphism(a.topology(), b.topology(), swap);
  ASSERT_TRUE(map);
  expect_map_correct(a.topology(), b.topology(), *map);
  for (VertexHandle v : a.topology().vertices()) {
    const Vec3 p = a.position(v);
    EXPECT_LT((b.position((*map)(v)) - Vec3(p.y(), p.x(), p.z())).norm(), 1e-12);
  }
  // Conflicting pairs: one vertex of a fixed to two vertices of b.
  IsomorphismOptions conflict;
  conflict.fixed_vertices = {{VertexHandle(0), VertexHandle(0)}, {VertexHandle(0), VertexHandle(1)}};
  EXPECT_FALSE(find_isomorphism(a.topology(), a.topology(), conflict));
  IsomorphismOptions dead;
  dead.fixed_vertices = {{VertexHandle(100000), VertexHandle(0)}};
  EXPECT_THROW((void)find_isomorphism(a.topology(), a.topology(), dead), std::invalid_argument);
}

TEST(Isomorphism, DifferentGridsAreRejected) {
  EXPECT_FALSE(find_isomorphism(grid(2, 2, 2).topology(), grid(1, 2, 4).topology()));
  EXPECT_FALSE(find_isomorphism(grid(2, 2, 3).topology(), grid(1, 3, 4).topology()));
}

// ---- non-cell-complex states ----------------------------------------------------------------------------

// A cube with an atomic pillow on its top face (as in hex_topology_test): pillow hexes P1 and P2 on the same
// 8 vertices sharing 5 quads, their bottoms Q1 and Q2 two quads on the cube's top vertices and edges.
enum class PillowVariant {
  standard,     // cube and P1 on Q1, P2 on Q2
  cube_on_q2,   // cube and P2 on Q2, P1 on Q1: the same state with P1, P2 swapped
  share_six,    // cube alone on Q1, P1 and P2 both on Q2: they share 6 quads
};

struct PillowBuild {
  HexTopology t;
  std::array<VertexHandle, 12> v;
  HexHandle cube, p1, p2;
};

// Corner list and quads of a hex re-listed by a cube symmetry (the same hex, other local numbers).
void add_relisted_hex(HexTopology& t, const std::array<VertexHandle, 8>& corners, const std::array<QuadHandle, 6>& quads,
                      const CubeSymmetry& s, HexHandle& out) {
  std::array<VertexHandle, 8> c2;
  std::array<QuadHandle, 6> q2;
  for (int i = 0; i < 8; ++i) c2[i] = corners[s.corner[i]];
  for (int f = 0; f < 6; ++f) q2[f] = quads[s.face[f]];
  out = t.add_hex(c2, q2);
}

// `shuffle` permutes the order of creation; `symmetry[k]` re-lists the k-th hex (cube, P1, P2).
PillowBuild make_pillow(PillowVariant variant, std::uint64_t shuffle = 0, std::array<int, 3> symmetry = {0, 0, 0}) {
  PillowBuild s;
  HexTopology& t = s.t;
  std::array<int, 12> order;
  std::iota(order.begin(), order.end(), 0);
  if (shuffle != 0) {
    std::mt19937_64 rng(shuffle);
    std::shuffle(order.begin(), order.end(), rng);
  }
  std::array<VertexHandle, 12> created;
  for (auto& x : created) x = t.add_vertex();
  auto& v = s.v;
  for (int i = 0; i < 12; ++i) v[i] = created[order[i]];
  std::array<EdgeHandle, 12> ce;
  for (int i = 0; i < 12; ++i) ce[i] = t.add_edge(v[reference_hex::edge_corners[i][0]], v[reference_hex::edge_corners[i][1]]);
  auto quad_of = [&](std::array<int, 4> c, std::array<EdgeHandle, 4> e) { return t.add_quad({v[c[0]], v[c[1]], v[c[2]], v[c[3]]}, e); };
  std::array<EdgeHandle, 4> up{t.add_edge(v[4], v[8]), t.add_edge(v[5], v[9]), t.add_edge(v[6], v[10]), t.add_edge(v[7], v[11])};
  std::array<EdgeHandle, 4> inner{t.add_edge(v[8], v[9]), t.add_edge(v[9], v[10]), t.add_edge(v[10], v[11]), t.add_edge(v[11], v[8])};
  // Quads in reverse order when shuffled, so that handles differ too.
  std::vector<std::function<QuadHandle()>> makers;
  std::array<QuadHandle, 6> cq;
  QuadHandle q1, q2, top, x0, x1, y0, y1;
  makers.push_back([&] { return cq[0] = quad_of({0, 4, 7, 3}, {ce[8], ce[7], ce[11], ce[3]}); });
  makers.push_back([&] { return cq[1] = quad_of({1, 2, 6, 5}, {ce[1], ce[10], ce[5], ce[9]}); });
  makers.push_back([&] { return cq[2] = quad_of({0, 1, 5, 4}, {ce[0], ce[9], ce[4], ce[8]}); });
  makers.push_back([&] { return cq[3] = quad_of({3, 7, 6, 2}, {ce[11], ce[6], ce[10], ce[2]}); });
  makers.push_back([&] { return cq[4] = quad_of({0, 3, 2, 1}, {ce[3], ce[2], ce[1], ce[0]}); });
  makers.push_back([&] { return q1 = quad_of({4, 5, 6, 7}, {ce[4], ce[5], ce[6], ce[7]}); });
  makers.push_back([&] { return q2 = quad_of({5, 6, 7, 4}, {ce[5], ce[6], ce[7], ce[4]}); });
  makers.push_back([&] { return top = quad_of({8, 9, 10, 11}, inner); });
  makers.push_back([&] { return x0 = quad_of({4, 8, 11, 7}, {up[0], inner[3], up[3], ce[7]}); });
  makers.push_back([&] { return x1 = quad_of({5, 6, 10, 9}, {ce[5], up[2], inner[1], up[1]}); });
  makers.push_back([&] { return y0 = quad_of({4, 5, 9, 8}, {ce[4], up[1], inner[0], up[0]}); });
  makers.push_back([&] { return y1 = quad_of({7, 11, 10, 6}, {up[3], inner[2], up[2], ce[6]}); });
  if (shuffle != 0) std::reverse(makers.begin(), makers.end());
  for (auto& make : makers) make();
  const QuadHandle cube_top = variant == PillowVariant::cube_on_q2 ? q2 : q1;
  const QuadHandle p1_bottom = variant == PillowVariant::share_six ? q2 : q1;
  cq[5] = cube_top;
  const std::array<VertexHandle, 8> cube{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
  const std::array<VertexHandle, 8> pillow{v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]};
  const auto sym = cube_symmetries();
  auto add_cube = [&] { add_relisted_hex(t, cube, cq, sym[symmetry[0]], s.cube); };
  auto add_p1 = [&] { add_relisted_hex(t, pillow, {x0, x1, y0, y1, p1_bottom, top}, sym[symmetry[1]], s.p1); };
  auto add_p2 = [&] { add_relisted_hex(t, pillow, {x0, x1, y0, y1, q2, top}, sym[symmetry[2]], s.p2); };
  if (shuffle != 0) {
    add_p2();
    add_cube();
    add_p1();
  } else {
    add_cube();
    add_p1();
    add_p2();
  }
  return s;
}

IsomorphismOptions vertices_fixed(const PillowBuild& a, const PillowBuild& b) {
  IsomorphismOptions options;
  for (int i = 0; i < 12; ++i) options.fixed_vertices.emplace_back(a.v[i], b.v[i]);
  return options;
}

TEST(Isomorphism, PillowIsIsomorphicToARenumberedCopy) {
  const PillowBuild a = make_pillow(PillowVariant::standard);
  // Symmetry 1 is a rotation; the last symmetry of the list a reflection.
  const PillowBuild b = make_pillow(PillowVariant::standard, 42, {1, 5, 47});
  const auto map = find_isomorphism(a.t, b.t);
  ASSERT_TRUE(map);
  expect_map_correct(a.t, b.t, *map);
  EXPECT_EQ((*map)(a.p1), b.p1);
  EXPECT_EQ((*map)(a.p2), b.p2);
  const auto fixed = find_isomorphism(a.t, b.t, vertices_fixed(a, b));
  ASSERT_TRUE(fixed);
  expect_map_correct(a.t, b.t, *fixed);
  for (int i = 0; i < 12; ++i) EXPECT_EQ((*fixed)(a.v[i]), b.v[i]);
  // P2 re-listed by a reflection while the cube and P1 are not: no orientation-preserving map.
  IsomorphismOptions oriented;
  oriented.preserve_orientation = true;
  EXPECT_FALSE(find_isomorphism(a.t, b.t, oriented));
  const PillowBuild rotated = make_pillow(PillowVariant::standard, 42, {1, 5, 9});
  EXPECT_TRUE(find_isomorphism(a.t, rotated.t, oriented));
}

TEST(Isomorphism, PillowWithTheCubeOnTheOtherQuadSwapsThePillowHexes) {
  const PillowBuild a = make_pillow(PillowVariant::standard);
  const PillowBuild b = make_pillow(PillowVariant::cube_on_q2, 3);
  const auto map = find_isomorphism(a.t, b.t, vertices_fixed(a, b));
  ASSERT_TRUE(map);
  expect_map_correct(a.t, b.t, *map);
  EXPECT_EQ((*map)(a.p1), b.p2);
  EXPECT_EQ((*map)(a.p2), b.p1);
}

TEST(Isomorphism, PillowHexesSharingSixQuadsAreADifferentState) {
  const PillowBuild a = make_pillow(PillowVariant::standard);
  const PillowBuild b = make_pillow(PillowVariant::share_six);
  // Same vertices, edges and quads by vertex set, same counts: only the explicit quads differ.
  EXPECT_EQ(a.t.num_quads(), b.t.num_quads());
  EXPECT_EQ(a.t.boundary_quads().size(), b.t.boundary_quads().size());
  EXPECT_FALSE(find_isomorphism(a.t, b.t));
  EXPECT_FALSE(find_isomorphism(a.t, b.t, vertices_fixed(a, b)));
  EXPECT_TRUE(find_isomorphism(b.t, make_pillow(PillowVariant::share_six, 9, {3, 30, 17}).t));
}

// ---- tombstones and dangling entities -------------------------------------------------------------------

TEST(Isomorphism, TombstonesAreIgnored) {
  HexMesh mesh = grid(3, 3, 3);
  HexTopology a = mesh.topology();
  // Delete a corner hex and its quads that no other hex uses; their outer edges stay, on no quad.
  const HexHandle corner(0);
  const auto quads = a.hex_quads(corner);
  const std::vector<QuadHandle> faces(quads.begin(), quads.end());
  a.delete_hex(corner);
  for (QuadHandle q : faces)
    if (a.num_quad_hexes(q) == 0) a.delete_quad(q);
  // And the hex in the middle of the bottom face of the block, with its lone outer quad.
  const HexHandle side(4);
  const auto side_quads = a.hex_quads(side);
  const std::vector<QuadHandle> side_faces(side_quads.begin(), side_quads.end());
  a.delete_hex(side);
  for (QuadHandle q : side_faces)
    if (a.num_quad_hexes(q) == 0) a.delete_quad(q);
  HexTopology compacted = a;
  compacted.compact();
  ASSERT_EQ(compacted.num_hexes(), 25u);
  const auto map = find_isomorphism(a, compacted);
  ASSERT_TRUE(map);
  expect_map_correct(a, compacted, *map);
  EXPECT_FALSE((*map).hexes[0].is_valid());
  const auto back = find_isomorphism(compacted, a);
  ASSERT_TRUE(back);
  expect_map_correct(compacted, a, *back);
  // Without the dangling edges the counts differ.
  HexTopology trimmed = compacted;
  for (EdgeHandle e : compacted.edges())
    if (compacted.edge_valence(e) == 0) trimmed.delete_edge(e);
  EXPECT_FALSE(find_isomorphism(a, trimmed));
}

// A cube with a dangling quad on one of its edges, a dangling edge at a corner and an isolated vertex.
HexTopology cube_with_dangling(bool reversed) {
  HexMesh mesh = grid(1, 1, 1);
  HexTopology t = mesh.topology();
  std::vector<VertexHandle> extra;
  for (int i = 0; i < 4; ++i) extra.push_back(t.add_vertex());
  if (reversed) std::reverse(extra.begin(), extra.end());
  // Quad on cube edge 0-1 with new vertices extra[0], extra[1].
  const EdgeHandle base = t.quad_edges(t.hex_quads(HexHandle(0))[4])[3];  // on the bottom face
  const auto ends = t.edge_vertices(base);
  const EdgeHandle e1 = t.add_edge(ends[1], extra[0]);
  const EdgeHandle e2 = t.add_edge(extra[0], extra[1]);
  const EdgeHandle e3 = t.add_edge(extra[1], ends[0]);
  t.add_quad({ends[0], ends[1], extra[0], extra[1]}, {base, e1, e2, e3});
  t.add_edge(VertexHandle(6), extra[2]);
  (void)extra[3];  // isolated
  return t;
}

TEST(Isomorphism, DanglingAndIsolatedEntitiesAreMatched) {
  const HexTopology a = cube_with_dangling(false);
  const HexTopology b = cube_with_dangling(true);
  const auto map = find_isomorphism(a, b);
  ASSERT_TRUE(map);
  expect_map_correct(a, b, *map);
  // The extra vertices are 8..11 in a and 11..8 in b: a's isolated vertex 11 is b's 8, b's 9 ends the
  // dangling edge and b's 10 is a corner of the dangling quad. Only the first can be fixed.
  for (const auto& [target, possible] : {std::pair{8u, true}, std::pair{9u, false}, std::pair{10u, false}}) {
    IsomorphismOptions fixed;
    fixed.fixed_vertices = {{VertexHandle(11), VertexHandle(target)}};
    EXPECT_EQ(find_isomorphism(a, b, fixed).has_value(), possible) << "onto vertex " << target;
  }
}

// ---- speed ----------------------------------------------------------------------------------------------

TEST(Isomorphism, TwentyCubedGridAgainstARenumberedCopy) {
  const HexMesh mesh = grid(20, 20, 20);
  const HexMesh copy = rotated_copy(mesh, 2024);
  const auto start = std::chrono::steady_clock::now();
  const auto map = find_isomorphism(mesh.topology(), copy.topology());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(map);
  EXPECT_TRUE(is_isomorphism(mesh.topology(), copy.topology(), *map));
  RecordProperty("seconds", std::to_string(seconds));
  std::cout << "[ timing ] 20x20x20 grid vs renumbered copy: " << seconds << " s\n";
  EXPECT_LT(seconds, 10.0);  // generous: Debug builds and shared cores
}

}  // namespace
}  // namespace hexdual
