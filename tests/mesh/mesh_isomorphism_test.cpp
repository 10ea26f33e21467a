#include "hexdual/mesh/mesh_isomorphism.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual {
namespace {

HexMesh grid(int nx, int ny, int nz) {
  GridOptions options;
  options.nx = nx;
  options.ny = ny;
  options.nz = nz;
  return make_grid(options);
}

// The mesh with points and hexes shuffled and every corner list rotated by a random cube rotation.
HexMesh shuffled_copy(const HexMesh& mesh, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const HexTopology& t = mesh.topology();
  std::vector<std::uint32_t> point_of(t.num_vertices());
  std::iota(point_of.begin(), point_of.end(), 0U);
  std::shuffle(point_of.begin(), point_of.end(), rng);
  HexMeshSource copy;
  copy.points.resize(point_of.size());
  for (VertexHandle v : t.vertices()) copy.points[point_of[v.index()]] = mesh.position(v);
  for (HexHandle h : t.hexes()) {
    const CubeSymmetry& s = cube_symmetries()[rng() % 24];
    std::array<std::uint32_t, 8> corners{};
    for (int c = 0; c < 8; ++c) corners[c] = point_of[t.hex_vertices(h)[s.corner[c]].index()];
    copy.hexes.push_back(corners);
  }
  std::shuffle(copy.hexes.begin(), copy.hexes.end(), rng);
  return build_hex_mesh(copy).mesh;
}

void expect_positions_kept_on_boundary(const HexMesh& a, const HexMesh& b, const IsomorphismMap& map) {
  for (QuadHandle q : a.topology().boundary_quads())
    for (VertexHandle v : a.topology().quad_vertices(q)) EXPECT_LT((a.position(v) - b.position(map(v))).norm(), 1e-9);
}

TEST(MeshIsomorphism, GridWithItsBoundaryFixedAgainstAShuffledCopy) {
  const HexMesh a = grid(3, 4, 2);
  const HexMesh b = shuffled_copy(a, 17);
  const auto map = find_isomorphism_fixing_boundary(a, b, 1e-9);
  ASSERT_TRUE(map);
  EXPECT_TRUE(is_isomorphism(a.topology(), b.topology(), *map));
  expect_positions_kept_on_boundary(a, b, *map);
  // On a grid the boundary fixes everything: interior vertices land at their own positions too.
  for (VertexHandle v : a.topology().vertices()) EXPECT_LT((a.position(v) - b.position((*map)(v))).norm(), 1e-9);
  IsomorphismOptions oriented;
  oriented.preserve_orientation = true;
  EXPECT_TRUE(find_isomorphism_fixing_boundary(a, b, 1e-9, oriented));
}

TEST(MeshIsomorphism, TransposedGridsAreIsomorphicButNotWithTheBoundaryFixed) {
  const HexMesh a = grid(2, 3, 4);
  const HexMesh b = grid(3, 2, 4);
  EXPECT_TRUE(find_isomorphism(a.topology(), b.topology()));
  EXPECT_FALSE(pair_boundary_vertices(a, b, 1e-9));
  EXPECT_FALSE(find_isomorphism_fixing_boundary(a, b, 1e-9));
}

TEST(MeshIsomorphism, BoundaryPairingNeedsOneToOnePositions) {
  const HexMesh a = grid(2, 2, 2);
  const auto pairs = pair_boundary_vertices(a, a, 1e-9);
  ASSERT_TRUE(pairs);
  EXPECT_EQ(pairs->size(), 26u);
  for (const auto& [x, y] : *pairs) EXPECT_EQ(x, y);
  // A tolerance as large as the spacing makes partners ambiguous.
  EXPECT_FALSE(pair_boundary_vertices(a, a, 1.0));
  // A moved boundary vertex has no partner.
  HexMesh moved = a;
  moved.set_position(VertexHandle(0), Vec3(-0.5, 0, 0));
  EXPECT_FALSE(find_isomorphism_fixing_boundary(a, moved, 1e-9));
  EXPECT_TRUE(find_isomorphism(a.topology(), moved.topology()));
}

// bern-flips.md: the two sides of a 4-4 flip are isomorphic as abstract complexes but not relative to their
// common boundary.
TEST(MeshIsomorphism, FourFourFlipSidesDifferOnlyWithTheBoundaryFixed) {
  for (const auto& [one, other] : {std::pair{"11a", "11b"}, std::pair{"00a", "00b"}}) {
    const HexMesh a = make_bern_flip_side(one);
    const HexMesh b = make_bern_flip_side(other);
    ASSERT_EQ(a.topology().num_hexes(), 4u);
    ASSERT_EQ(b.topology().num_hexes(), 4u);
    const auto free_map = find_isomorphism(a.topology(), b.topology());
    ASSERT_TRUE(free_map) << one << " vs " << other;
    EXPECT_TRUE(is_isomorphism(a.topology(), b.topology(), *free_map));
    ASSERT_TRUE(pair_boundary_vertices(a, b, 1e-9)) << "the two sides share their boundary";
    EXPECT_FALSE(find_isomorphism_fixing_boundary(a, b, 1e-9)) << one << " vs " << other;
  }
}

TEST(MeshIsomorphism, EveryFlipSideIsItselfWithTheBoundaryFixed) {
  for (const std::string& name : bern_flip_side_names()) {
    const HexMesh side = make_bern_flip_side(name);
    const HexMesh copy = shuffled_copy(side, 99);
    const auto map = find_isomorphism_fixing_boundary(side, copy, 1e-9);
    ASSERT_TRUE(map) << name;
    expect_positions_kept_on_boundary(side, copy, *map);
    // Sides of other flips, with other hex counts, are not.
    const HexMesh across = make_bern_flip_side(bern_flip_other_side(name));
    if (across.topology().num_hexes() != side.topology().num_hexes()) {
      EXPECT_FALSE(find_isomorphism(side.topology(), across.topology())) << name;
    }
  }
}

TEST(BoundaryPairing, TheProblemNamesTheVertexAndWhy) {
  const HexMesh cube = make_grid({});
  EXPECT_EQ(boundary_pairing_problem(cube, cube, 1e-9), "");
  // A tolerance as large as an edge: vertex 0 at the origin is within 1 of itself and of its 3 neighbours.
  EXPECT_EQ(boundary_pairing_problem(cube, cube, 1.0),
            "boundary vertex 0 of A, at (0, 0, 0), has 4 boundary vertices of B within 1 (a smaller tolerance?)");
  const HexMesh two = make_grid({.nx = 2});
  EXPECT_EQ(boundary_pairing_problem(cube, two, 1e-9, "cube", "two"),
            "cube has 8 boundary vertices, two has 12");
  HexMesh moved = cube;
  moved.set_position(VertexHandle(7), Vec3(0, 1, 1.5));
  EXPECT_EQ(boundary_pairing_problem(moved, cube, 1e-9),
            "boundary vertex 7 of A, at (0, 1, 1.5), has no boundary vertex of B within 1e-09");
}

}  // namespace
}  // namespace hexdual
