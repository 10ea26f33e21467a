// The identity of the paper's section 4.2, O + CP + CP + OC + CP + OC + CP + OC + OC - FS = O + FS, with the
// chord push CP = AP then OC, on the two hexes of side 20 (H0 = (v2 v8 v11 v5 v3 v9 v12 v6) on top of
// H1 = (v1 v7 v10 v4 v2 v8 v11 v5), sharing F = (v2 v8 v11 v5)).
//
// The 12 operations before the inverse FS are 4 AP and 8 OC (five of k = 1, two of k = 2, one of k = 3), as
// ../shared/docs/bern-flips.md describes them; the places were chosen by printing the state after each step.
// Each CP pushes a pillow through one side of the hex pair: its AP goes on H0's boundary quad (CP1) or on a
// quad inside the previous pillow, its OC1 folds the new pillow onto a boundary quad of H0 along an edge.
// The reference states are built independently of the 12 steps: FS applied twice (on F, then on the F* it
// makes) for the state before the inverse FS, and the 4-cube side 02 for the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "hexdual/flip/flip_recipe.h"
#include "hexdual/flip/recipe_state.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/face_shrink.h"
#include "flip/flip_test_support.h"
#include "ops/ops_test_support.h"

namespace hexdual {
namespace {

using test::broken_incidences;
using test::counts;
using test::named_hexes;
using test::topology_errors;

// Side 20's x+ quads are H0's (v8 v11 v12 v9) and H1's (v7 v10 v11 v8), the y+ quads (v5 v6 v12 v11) and
// (v4 v5 v11 v10), the y- quads (v2 v8 v9 v3) and (v1 v7 v8 v2), the x- quads (v2 v5 v6 v3) and (v1 v2 v5 v4).
// AP's new vertices follow the quad as written (n1..n4 for the first AP); OC2 and OC3 name the copies of the
// vertices they split.
constexpr const char* paper_sequence =
    "from 20\n"
    "# CP1: the pillow on H0's x+ quad, folded onto H1's x+ quad along v8-v11 (MOAB's chord push)\n"
    "ap quad(v8 v11 v12 v9)\n"
    "oc quad(v7 v10 v11 v8):boundary quad(v8 v11 n2 n1)\n"
    "# CP2: a pillow on the first pillow's y+ quad, folded onto H0's y+ quad along v11-v12\n"
    "ap quad(v12 v11 v10 n3)\n"
    "oc quad(v5 v6 v12 v11):boundary quad(v12 v11 n6 n5)\n"
    "# OC2 onto H1's y+ quad (splits v11: n9)\n"
    "oc quad(v4 v5 v11 v10):boundary quad(v11 v10 n7 v5)\n"
    "# CP3: a pillow on the first pillow's y- quad, folded onto H0's y- quad along v8-v9\n"
    "ap quad(v8 v9 n4 v7)\n"
    "oc quad(v2 v8 v9 v3):boundary quad(v8 v9 n11 n10)\n"
    "# OC2 onto H1's y- quad (splits v8: n14)\n"
    "oc quad(v1 v7 v8 v2):boundary quad(v7 v8 v2 n13)\n"
    "# CP4: a pillow on the second pillow's x- quad, folded onto H0's x- quad along v5-v6\n"
    "ap quad(v5 v4 n8 v6)\n"
    "oc quad(v2 v5 v6 v3):boundary quad(v5 v6 n18 n15)\n"
    "# OC1 of the third pillow's x- quad with the fourth pillow's, along v2-v3\n"
    "oc quad(v2 v3 n12 v1) quad(v2 v3 n17 n16)\n"
    "# OC3 of H1's x- quad with the quad on the same four vertices (splits v2, v5: n19, n20)\n"
    "oc quad(v1 v2 v5 v4):boundary quad(v5 v4 v1 v2):interior\n";

// The paper's picture of the state before -FS, as counts: "the two original hexes, surrounded by a 4-sided
// ring of elements, where each segment of the ring consists of two hexes sharing two faces". Returns, per n,
// how many pairs of hexes share n quads, counting every pair that shares 2 or more and, among the pairs that
// share 1, only those with neither hex in a segment (the two original hexes). The picture gives {1: 1, 2: 4}
// (not a cell complex: that is the paper's state, and so FS(FS(O)) too).
std::map<int, int> pairs_sharing_quads(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> shared;
  for (QuadHandle q : t.quads()) {
    const auto hexes = t.quad_hexes(q);
    if (!hexes[0].is_valid() || !hexes[1].is_valid()) continue;
    ++shared[std::minmax(hexes[0].index(), hexes[1].index())];
  }
  // A hex is in a segment when it shares two quads with another hex; the original pair is the one pair
  // left that shares a quad and whose hexes are in no segment.
  std::set<std::uint32_t> in_segment;
  for (const auto& [pair, n] : shared)
    if (n == 2) in_segment.insert({pair.first, pair.second});
  std::map<int, int> result;
  for (const auto& [pair, n] : shared)
    if (n >= 2 || (!in_segment.count(pair.first) && !in_segment.count(pair.second))) ++result[n];
  EXPECT_EQ(in_segment.size(), 8u) << "the four segments do not have 8 distinct hexes";
  return result;
}

// FS applied twice to side 20: on F, then on the inner quad F* the first FS made.
HexMesh face_shrink_twice_of_side_20() {
  HexMesh mesh = make_bern_flip_side("20");
  QuadHandle f;
  for (QuadHandle q : mesh.topology().quads())
    if (!mesh.topology().is_boundary(q)) f = q;  // side 20 has one interior quad
  const TopologyChange first = face_shrink(mesh, f);
  (void)face_shrink(mesh, first.created_quads.at(0));
  return mesh;
}

TEST(PaperIdentity, ChordPushesAndOpenCollapsesThenInverseFaceShrinkGiveTheFaceShrink) {
  const FlipRecipe sequence = parse_flip_recipe(paper_sequence);
  ASSERT_EQ(sequence.steps.size(), 12u);
  int aps = 0, ocs = 0;
  for (const RecipeStep& step : sequence.steps) {
    aps += step.operation == "ap" ? 1 : 0;
    ocs += step.operation == "oc" ? 1 : 0;
  }
  EXPECT_EQ(aps, 4);
  EXPECT_EQ(ocs, 8);

  RecipeState state("20");
  for (const RecipeStep& step : sequence.steps) {
    ASSERT_NO_THROW((void)state.apply(step)) << "line " << step.line << " '" << format_recipe_step(step)
                                            << "' on\n" << named_hexes(state);
    EXPECT_TRUE(broken_incidences(state.mesh()).empty()) << "after line " << step.line;
  }

  // The paper's state before -FS: the two hexes inside a ring of four segments of two hexes each.
  // FS adds (4, 12, 12, 4) to side 20's (12, 20, 11, 2), twice.
  EXPECT_EQ(counts(state.mesh()), (std::array<long long, 4>{20, 44, 35, 10})) << named_hexes(state);
  EXPECT_EQ(pairs_sharing_quads(state.mesh()), (std::map<int, int>{{1, 1}, {2, 4}})) << named_hexes(state);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(state.mesh(), face_shrink_twice_of_side_20(), 1e-9).has_value())
      << "the state after 12 steps is not FS(FS(side 20)):\n" << named_hexes(state);

  // -FS on the quad between the two original hexes, now (n19 n14 n9 n20), leaves O + FS = side 02.
  const RecipeStep inverse_fs = parse_flip_recipe("from 20\nfs-inverse quad(n19 n14 n9 n20)\n").steps.at(0);
  ASSERT_NO_THROW((void)state.apply(inverse_fs)) << named_hexes(state);
  EXPECT_EQ(counts(state.mesh()), (std::array<long long, 4>{16, 32, 23, 6}));
  EXPECT_TRUE(topology_errors(state.mesh()).empty()) << named_hexes(state);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(state.mesh(), make_bern_flip_side("02"), 1e-9).has_value())
      << "the end state is not side 02:\n" << named_hexes(state);
}

}  // namespace
}  // namespace hexdual
