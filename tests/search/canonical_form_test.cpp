// The canonical form against the exact isomorphism test: equal forms exactly when find_isomorphism finds
// a map (free, or with the boundary fixed), on random relabellings of the kernel (entities, cycles and hex
// corner lists shuffled), on states after random operations (pillows, doubled edges, quads on one vertex
// set) and on the two sides of the 4-4 flips, isomorphic free but not with the boundary fixed.
#include "hexdual/search/canonical_form.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/search/boundary_labels.h"
#include "hexdual/topology/isomorphism.h"
#include "test_support.h"

namespace hexdual {
namespace {

// A copy of the kernel with every kind of entity created in a random order, each edge's ends swapped at
// random, each quad's cycle rotated and reversed at random and each hex's corners re-listed by a random
// cube symmetry. Works on any state the kernel holds (no vertex look-up).
HexMesh shuffled_copy(const HexMesh& mesh, std::uint64_t seed) {
  const HexTopology& t = mesh.topology();
  std::mt19937_64 rng(seed);
  auto shuffled = [&](auto range) {
    std::vector<std::uint32_t> out;
    for (auto h : range) out.push_back(h.index());
    std::shuffle(out.begin(), out.end(), rng);
    return out;
  };
  HexMesh copy;
  std::vector<VertexHandle> vertex(t.vertex_capacity());
  std::vector<EdgeHandle> edge(t.edge_capacity());
  std::vector<QuadHandle> quad(t.quad_capacity());
  for (std::uint32_t v : shuffled(t.vertices())) vertex[v] = copy.add_vertex(mesh.position(VertexHandle(v)));
  for (std::uint32_t e : shuffled(t.edges())) {
    auto ends = t.edge_vertices(EdgeHandle(e));
    if (rng() % 2) std::swap(ends[0], ends[1]);
    edge[e] = copy.add_edge(vertex[ends[0].index()], vertex[ends[1].index()]);
  }
  for (std::uint32_t q : shuffled(t.quads())) {
    const int start = static_cast<int>(rng() % 4);
    const bool reverse = rng() % 2;
    std::array<VertexHandle, 4> vs;
    std::array<EdgeHandle, 4> es;
    for (int i = 0; i < 4; ++i) {
      if (!reverse) {
        vs[i] = vertex[t.quad_vertex(QuadHandle(q), (start + i) % 4).index()];
        es[i] = edge[t.quad_edges(QuadHandle(q))[(start + i) % 4].index()];
      } else {  // vertices start, start-1, ...; the edge from vertex k to k-1 is edge k-1
        vs[i] = vertex[t.quad_vertex(QuadHandle(q), (start - i + 8) % 4).index()];
        es[i] = edge[t.quad_edges(QuadHandle(q))[(start - i + 7) % 4].index()];
      }
    }
    quad[q] = copy.add_quad(vs, es);
  }
  for (std::uint32_t h : shuffled(t.hexes())) {
    const CubeSymmetry& s = cube_symmetries()[rng() % 48];
    std::array<VertexHandle, 8> corners;
    std::array<QuadHandle, 6> quads;
    for (int c = 0; c < 8; ++c) corners[c] = vertex[t.hex_vertices(HexHandle(h))[s.corner[c]].index()];
    for (int f = 0; f < 6; ++f) quads[f] = quad[t.hex_quads(HexHandle(h))[s.face[f]].index()];
    copy.add_hex(corners, quads);
  }
  return copy;
}

CanonicalForm fixed_form(const HexMesh& mesh, const BoundaryLabelling& labelling) {
  return canonical_form(mesh.topology(), labelling.labels(mesh));
}

bool isomorphic_fixing_boundary(const HexMesh& a, const HexMesh& b) {
  return find_isomorphism_fixing_boundary(a, b, 1e-9).has_value();
}

// A few random operations: the states a search meets (pillows, OC leftovers).
HexMesh random_state(const std::string& side, std::uint64_t seed, int steps) {
  HexMesh mesh = make_bern_flip_side(side);
  std::mt19937_64 rng(seed);
  for (int done = 0, tries = 0; done < steps && tries < 2000; ++tries) {
    const HexTopology& t = mesh.topology();
    std::vector<QuadHandle> quads(t.quads().begin(), t.quads().end());
    std::vector<HexHandle> hexes(t.hexes().begin(), t.hexes().end());
    const QuadHandle q = quads[rng() % quads.size()];
    const QuadHandle r = quads[rng() % quads.size()];
    try {
      switch (rng() % 5) {
        case 0: atomic_pillow(mesh, q); break;
        case 1: face_shrink(mesh, q); break;
        case 2: atomic_pillow_inverse(mesh, hexes[rng() % hexes.size()]); break;
        case 3: face_shrink_inverse(mesh, q); break;
        default: open_collapse(mesh, q, r); break;
      }
      ++done;
    } catch (const OperationError&) {
    }
  }
  return mesh;
}

TEST(CanonicalForm, InvariantUnderRandomRelabellingOfEveryBernSide) {
  for (const std::string& name : bern_flip_side_names()) {
    const HexMesh mesh = make_bern_flip_side(name);
    const BoundaryLabelling labelling(mesh);
    const CanonicalForm free = canonical_form(mesh.topology());
    const CanonicalForm fixed = fixed_form(mesh, labelling);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const HexMesh copy = shuffled_copy(mesh, seed);
      ASSERT_TRUE(find_isomorphism(mesh.topology(), copy.topology())) << name;
      EXPECT_EQ(canonical_form(copy.topology()), free) << name << " seed " << seed;
      EXPECT_EQ(fixed_form(copy, labelling), fixed) << name << " seed " << seed;
    }
  }
}

TEST(CanonicalForm, InvariantUnderRelabellingOfStatesThatAreNotCellComplexes) {
  int pillows = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HexMesh state = random_state(seed % 2 ? "21" : "11a", seed, 3 + seed % 4);
    const BoundaryLabelling labelling(state);
    const CanonicalForm form = fixed_form(state, labelling);
    for (HexHandle h : state.topology().hexes()) {
      try {
        check_atomic_pillow_inverse(state, h);
        ++pillows;
        break;
      } catch (const OperationError&) {
      }
    }
    for (std::uint64_t k = 0; k < 3; ++k) {
      const HexMesh copy = shuffled_copy(state, 100 * seed + k);
      ASSERT_TRUE(isomorphic_fixing_boundary(state, copy));
      EXPECT_EQ(fixed_form(copy, labelling), form) << "seed " << seed;
    }
  }
  EXPECT_GT(pillows, 3) << "the random states should include pillows";
}

TEST(CanonicalForm, HandPillowStateAndTheHexesSharingSixQuads) {
  test::PillowState pillow = test::pillow_state();
  const CanonicalForm form = canonical_form(pillow.mesh.topology());
  EXPECT_EQ(canonical_form(shuffled_copy(pillow.mesh, 3).topology()), form);
  EXPECT_NE(form, canonical_form(test::unit_cube().topology()));
}

TEST(CanonicalForm, FourFourFlipSidesAreEqualFreeButDifferWithTheBoundaryFixed) {
  for (const auto& [a_name, b_name] : {std::pair{"11a", "11b"}, std::pair{"00a", "00b"}}) {
    const HexMesh a = make_bern_flip_side(a_name);
    const HexMesh b = make_bern_flip_side(b_name);
    ASSERT_TRUE(find_isomorphism(a.topology(), b.topology())) << "independent: isomorphic free";
    ASSERT_FALSE(isomorphic_fixing_boundary(a, b)) << "independent: not with the boundary fixed";
    EXPECT_EQ(canonical_form(a.topology()), canonical_form(b.topology())) << a_name;
    const BoundaryLabelling labelling(a);
    EXPECT_NE(fixed_form(a, labelling), fixed_form(b, labelling)) << a_name;
  }
}

// Over pairs of random states of the same counts, equal forms exactly when find_isomorphism says so.
TEST(CanonicalForm, AgreesWithFindIsomorphismOnRandomStatePairs) {
  const HexMesh side = make_bern_flip_side("10");
  const BoundaryLabelling labelling(side);
  std::vector<HexMesh> states;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) states.push_back(random_state("10", seed, 1 + seed % 3));
  int equal = 0;
  int compared = 0;
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      const HexTopology& a = states[i].topology();
      const HexTopology& b = states[j].topology();
      if (a.num_vertices() != b.num_vertices() || a.num_edges() != b.num_edges() || a.num_hexes() != b.num_hexes())
        continue;
      ++compared;
      const bool iso = isomorphic_fixing_boundary(states[i], states[j]);
      const bool same = fixed_form(states[i], labelling) == fixed_form(states[j], labelling);
      EXPECT_EQ(same, iso) << "states " << i << " and " << j;
      equal += iso;
      EXPECT_EQ(canonical_form(a) == canonical_form(b), find_isomorphism(a, b).has_value()) << i << " " << j;
    }
  EXPECT_GT(equal, 5) << "some pairs must be isomorphic for the test to mean anything";
  EXPECT_GT(compared - equal, 5) << "and some not";
}

TEST(CanonicalForm, TwoComponentsAreCanonisedExactly) {
  // Two separate cubes, and two cubes sharing one vertex: different states with the same counts? No:
  // sharing a vertex changes the vertex count, so compare two cubes against a shuffled copy.
  HexMesh two = make_grid({.nx = 3, .ny = 1, .nz = 1});
  // Remove the middle hex (its quads and edges that nothing else uses) to leave two components.
  const HexTopology& t = two.topology();
  HexHandle middle;
  for (HexHandle h : t.hexes())
    if (std::abs(two.centroid(h).x() - 1.5) < 1e-9) middle = h;
  ASSERT_TRUE(middle.is_valid());
  const auto quads = t.hex_quads(middle);
  std::vector<QuadHandle> doomed(quads.begin(), quads.end());
  two.delete_hex(middle);
  for (QuadHandle q : doomed)
    if (t.num_quad_hexes(q) == 0) {
      const auto edges = t.quad_edges(q);
      std::vector<EdgeHandle> es(edges.begin(), edges.end());
      two.delete_quad(q);
      for (EdgeHandle e : es)
        if (t.edge_valence(e) == 0) two.delete_edge(e);
    }
  const CanonicalForm form = canonical_form(t);
  EXPECT_EQ(canonical_form(shuffled_copy(two, 9).topology()), form);
  const BoundaryLabelling labelling(two);
  EXPECT_EQ(fixed_form(shuffled_copy(two, 4), labelling), fixed_form(two, labelling));
}

TEST(CanonicalForm, DanglingQuadIsRefused) {
  HexMesh mesh = test::unit_cube();
  const HexTopology& t = mesh.topology();
  const QuadHandle q = *t.quads().begin();
  const auto v = t.quad_vertices(q);
  const auto e = t.quad_edges(q);
  mesh.add_quad(v, {e[0], e[1], e[2], e[3]});
  EXPECT_THROW((void)canonical_form(t), std::invalid_argument);
}

}  // namespace
}  // namespace hexdual
