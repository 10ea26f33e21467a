// The composition search rediscovers Bern's flips from the two 4-cube sides alone. Reference lengths are
// those of docs/bern-flips.md (found there by an independent prototype); each returned script is replayed
// through the `apply` path (parse_script + apply_operation, ids as written) on the side as generated, and
// the result is checked isomorphic to the other side with the boundary fixed.
#include "hexdual/search/composition_search.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/search/moves.h"
#include "mesh_fingerprint.h"
#include "search/search_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

std::string script_of(const std::vector<Move>& moves) {
  std::string text;
  for (const Move& m : moves) text += script_line(m) + "\n";
  return text;
}

using test::expect_script_reaches;

CompositionResult search(const std::string& from, const std::string& to, int max_depth,
                         OperationSet set = OperationSet{}) {
  CompositionSearchOptions options;
  options.max_depth = max_depth;
  options.operations = set;
  return find_composition(make_bern_flip_side(from), make_bern_flip_side(to), options);
}

void expect_shortest(const std::string& from, const std::string& to, std::size_t length) {
  const CompositionResult result = search(from, to, static_cast<int>(length) + 1);
  ASSERT_TRUE(result.found) << from << " -> " << to;
  // A bidirectional breadth-first search returns a shortest sequence: none of length - 1 or fewer exists.
  EXPECT_EQ(result.moves.size(), length) << from << " -> " << to << ":\n" << script_of(result.moves);
  expect_script_reaches(from, to, script_of(result.moves));
}

TEST(CountLowerBound, MatchesHandCounts) {
  const OperationSet all;
  // 30 -> 03: H 1 -> 7, V 8 -> 16: AP + FS (dH = 6 = 2 + 4, dV = 8 = 4 + 4).
  EXPECT_EQ(count_lower_bound(8, 1, 16, 7, all), 2);
  // 10 -> 01: dH = 2, dV = 2: one AP (+4 vertices) and one OC1 (-2): 2.
  EXPECT_EQ(count_lower_bound(14, 3, 16, 5, all), 2);
  // An odd change in H cannot be made; without AP an H change of 2 cannot either.
  EXPECT_FALSE(count_lower_bound(8, 1, 8, 2, all));
  EXPECT_FALSE(count_lower_bound(8, 1, 12, 3, OperationSet::parse("fs,oc")));
  // FS from AP and OC only: 2 AP (+8 vertices) and two OC1 (-4): 4; with the 2+2 patch (up to -4): 3.
  EXPECT_EQ(count_lower_bound(12, 2, 16, 6, OperationSet::parse("ap,oc")), 4);
  EXPECT_EQ(count_lower_bound(12, 2, 16, 6, OperationSet::parse("ap,oc,oc-patch")), 3);
  // OC1 (dV = -2) from AP and FS only: impossible, they change V by multiples of 4.
  EXPECT_FALSE(count_lower_bound(16, 4, 14, 4, OperationSet::parse("ap,fs")));
}

TEST(CompositionSearch, FaceShrinkFlipInOneOperation) {
  expect_shortest("20", "02", 1);
  expect_shortest("02", "20", 1);
}

TEST(CompositionSearch, ThreeZeroFlipInTwoOperations) {
  expect_shortest("30", "03", 2);
  expect_shortest("03", "30", 2);
}

TEST(CompositionSearch, NoneWithinTooSmallABound) {
  const CompositionResult result = search("30", "03", 1);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.exhausted_depth, 1);
}

TEST(CompositionSearch, ProgressIsReportedWithinAnExpansionAndCanStopTheSearch) {
  // The first expansion of a 2x2x2 grid applies a move per quad and more; the target is two operations
  // away, out of reach. With no interval the callback hears of each move, and a callback that throws
  // stops the search at once (as Ctrl-C does from Python).
  const HexMesh grid = make_grid({.nx = 2, .ny = 2, .nz = 2});
  HexMesh target = grid;
  (void)apply_operation(target, parse_operation("fs quad@1,0.5,0.5"));
  (void)apply_operation(target, parse_operation("ap quad@0.5,0.5,2"));
  CompositionSearchOptions options;
  options.max_depth = 1;
  options.progress_interval = std::chrono::milliseconds(0);
  std::size_t calls = 0;
  std::size_t last_moves = 0;
  options.progress = [&](const SearchProgress& p) {
    ++calls;
    EXPECT_GE(p.moves, last_moves);
    last_moves = p.moves;
  };
  const CompositionResult result = find_composition(grid, target, options);
  EXPECT_GT(result.moves_applied, 10u);
  EXPECT_GE(calls, result.moves_applied);  // once per move within the expansions, and after each state
  struct Stop {};
  std::size_t seen = 0;
  options.progress = [&](const SearchProgress& p) {
    seen = p.moves;
    throw Stop{};
  };
  EXPECT_THROW((void)find_composition(grid, target, options), Stop);
  EXPECT_EQ(seen, 1u);  // stopped at its first move
}

// The 30 side is one hex (8 boundary vertices); the 02 side has the boundary of the 20 side, two hexes on
// a shared face (12 vertices, all on the boundary): the message says how they differ.
TEST(CompositionSearch, DifferentBoundariesAreRefusedSayingHowTheyDiffer) {
  try {
    (void)search("30", "02", 3);
    FAIL() << "different boundaries were searched";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_EQ(message, "A and B do not have the same boundary: A has 8 boundary vertices, B has 12");
  }
}

TEST(CompositionSearchSlow, OneZeroFlipInFiveOperations) {
  expect_shortest("10", "01", 5);
  expect_shortest("01", "10", 5);
}

TEST(CompositionSearchSlow, TwoOneFlipInSixOperations) {
  expect_shortest("21", "12", 6);
  expect_shortest("12", "21", 6);
}

TEST(CompositionSearchSlow, ZeroZeroFlipInEightOperations) {
  expect_shortest("00a", "00b", 8);
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

std::string read_data(const std::string& name) { return test::project_file("tests/search/data/" + name); }

// The stored (1,1) composition: replayed by the apply path on side 11a, it gives side 11b.
TEST(CompositionSearch, StoredOneOneScriptTurnsSide11aInto11b) {
  const std::string script = read_data("flip_11a_to_11b.txt");
  ASSERT_FALSE(script.empty());
  EXPECT_EQ(parse_script(script).size(), 6U);
  expect_script_reaches("11a", "11b", script);
  const std::string back = read_data("flip_11b_to_11a.txt");
  EXPECT_EQ(parse_script(back).size(), 6U);
  expect_script_reaches("11b", "11a", back);
}

// With the 2+2 patch OC the (1,1) flip has a composition of 6 operations and none shorter.
TEST(CompositionSearchSlow, OneOneFlipWithThePatchOpenCollapseInSixOperations) {
  const CompositionResult result = search("11a", "11b", 6, OperationSet::parse("ap,fs,oc,oc-patch"));
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.moves.size(), 6U);
  expect_script_reaches("11a", "11b", script_of(result.moves));
}

// A Move made by hand with too few entities is an OperationError, as an illegal one is (review: it was
// std::out_of_range from vector::at, naming nothing).
TEST(Moves, AMoveWithTooFewEntitiesIsRefusedNamingThem) {
  HexMesh mesh = make_grid({.nx = 2});
  const std::string before = test::fingerprint(mesh);
  for (const Move& move : {Move{MoveKind::ap, {}, 0, 0}, Move{MoveKind::oc, {3}, 0, 1},
                           Move{MoveKind::oc_patch, {3, 4}, 0, 0}, Move{MoveKind::oc_patch, {3, 4}, 2, 0}}) {
    try {
      apply_move(mesh, move);
      ADD_FAILURE() << move_name(move) << " was applied";
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "move-handles") << error.what();
    }
  }
  EXPECT_EQ(test::fingerprint(mesh), before);
}

}  // namespace
}  // namespace hexdual
