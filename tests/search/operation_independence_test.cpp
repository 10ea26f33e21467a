// Section 3.1's claim: none of AP, OC, FS is a composition of the other two. What the counts prove and
// what the exhaustive search shows, each checked here (docs/search.md states the depths).
//  - AP changes the hex count by 2, FS by 4, OC by 0: AP is no composition of FS and OC (counts).
//  - AP and FS change the vertex count by multiples of 4, OC1 by 2: OC1 is no composition of AP and FS.
//  - FS from AP and OC: the counts allow it (2 AP + 2 OC1 have FS's counts); the search finds none up to
//    the depth below on side 20 (whose FS is side 02), although with FS allowed one move does it.
#include <gtest/gtest.h>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/search/composition_search.h"

namespace hexdual {
namespace {

CompositionResult search(const HexMesh& a, const HexMesh& b, const std::string& ops, int depth) {
  CompositionSearchOptions options;
  options.operations = OperationSet::parse(ops);
  options.max_depth = depth;
  return find_composition(a, b, options);
}

HexMesh after(const HexMesh& mesh, const Move& move) {
  HexMesh next = mesh;
  apply_move(next, move);
  return next;
}

Move first_move(const HexMesh& mesh, const std::string& ops, MoveKind kind, int shared_edges = 0) {
  for (const Move& m : legal_moves(mesh, OperationSet::parse(ops)))
    if (m.kind == kind && m.shared_edges == shared_edges) return m;
  throw std::logic_error("no such move");
}

// Without `ops`, no composition of up to 12 moves turns a into b, and the counts alone show it: the search
// keeps only the two end states.
void expect_ruled_out_by_counts(const HexMesh& a, const HexMesh& b, const std::string& ops) {
  const CompositionResult without = search(a, b, ops, 12);
  EXPECT_FALSE(without.found);
  EXPECT_EQ(without.forward_states + without.backward_states, 2U) << "the counts alone rule every state out";
}

// With `ops`, one move does it: the search could have found b, so "not found" above means something.
void expect_one_move_does_it(const HexMesh& a, const HexMesh& b, const std::string& ops, int depth) {
  const CompositionResult with = search(a, b, ops, depth);
  ASSERT_TRUE(with.found);
  EXPECT_EQ(with.moves.size(), 1U);
}

TEST(OperationIndependence, AtomicPillowIsNoCompositionOfFaceShrinkAndOpenCollapse) {
  const HexMesh a = make_bern_flip_side("21");
  const HexMesh b = after(a, first_move(a, "ap", MoveKind::ap));
  ASSERT_EQ(b.topology().num_hexes(), a.topology().num_hexes() + 2);
  EXPECT_FALSE(count_lower_bound(16, 3, 20, 5, OperationSet::parse("fs,oc,oc-patch")));
  expect_ruled_out_by_counts(a, b, "fs,oc,oc-patch");
  expect_one_move_does_it(a, b, "ap", 2);
}

TEST(OperationIndependence, OpenCollapseIsNoCompositionOfAtomicPillowAndFaceShrink) {
  const HexMesh a = make_grid({.nx = 4, .ny = 4, .nz = 4});  // OC1 needs an interior rim (open-collapse.md)
  const HexMesh b = after(a, first_move(a, "oc", MoveKind::oc, 1));
  ASSERT_EQ(b.topology().num_vertices() + 2, a.topology().num_vertices());
  expect_ruled_out_by_counts(a, b, "ap,fs");
  expect_one_move_does_it(a, b, "oc", 2);
}

TEST(OperationIndependence, FaceShrinkFromAtomicPillowAndOpenCollapseNeedsMoreThanSixOperations) {
  const HexMesh a = make_bern_flip_side("20");
  const HexMesh b = make_bern_flip_side("02");
  const CompositionResult without = search(a, b, "ap,oc", 7);
  EXPECT_FALSE(without.found);
  EXPECT_EQ(without.exhausted_depth, 7);
  EXPECT_GT(without.forward_states, 100U) << "the search must have looked, not only the counts";
  expect_one_move_does_it(a, b, "fs", 1);
}

TEST(OperationIndependenceSlow, FaceShrinkFromAtomicPillowAndOpenCollapseNeedsMoreThanNineOperations) {
  const CompositionResult without = search(make_bern_flip_side("20"), make_bern_flip_side("02"), "ap,oc", 9);
  EXPECT_FALSE(without.found);
  EXPECT_EQ(without.exhausted_depth, 9);
}

}  // namespace
}  // namespace hexdual
