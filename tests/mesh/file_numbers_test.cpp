// FileNumbers: names, coverage, and numbers handed on to the successors of replaced hexes.
#include "hexdual/mesh/file_numbers.h"

#include <gtest/gtest.h>

namespace hexdual {
namespace {

using Pairs = std::vector<std::pair<HexHandle, HexHandle>>;

TEST(FileNumbers, AListCoversItsPositionsButNotThoseWithoutANumber) {
  const FileNumbers numbers{"element", 0, {70, FileNumbers::none, 5}};
  EXPECT_TRUE(numbers.covers(0));
  EXPECT_FALSE(numbers.covers(1));
  EXPECT_TRUE(numbers.covers(2));
  EXPECT_FALSE(numbers.covers(3));
  EXPECT_EQ(numbers.name(2), "element 5");
  const FileNumbers unbounded{"element", 1, {}};
  EXPECT_TRUE(unbounded.covers(1000));
  const FileNumbers three{"element", 501, {}, 3};  // elements 501..503 of a file
  EXPECT_TRUE(three.covers(2));
  EXPECT_FALSE(three.covers(3));
  EXPECT_FALSE(FileNumbers{}.covers(0));  // no noun: no numbers
}

TEST(FileNumbers, ASuccessorTakesItsPredecessorsNumber) {
  // Elements 70, 5, 1017 at positions 0..2; an edit replaced 0 and 1 by 4 and 5 and made 3 and 6 new.
  FileNumbers numbers{"element", 0, {70, 5, 1017}};
  carry_numbers_to_successors(numbers, Pairs{{HexHandle(0), HexHandle(4)}, {HexHandle(1), HexHandle(5)}});
  EXPECT_EQ(numbers.numbers, (std::vector<std::uint64_t>{70, 5, 1017, FileNumbers::none, 70, 5}));
  EXPECT_FALSE(numbers.covers(3));
  EXPECT_FALSE(numbers.covers(6));
  // A second edit replaces 4 again: the number goes on down the chain.
  carry_numbers_to_successors(numbers, Pairs{{HexHandle(4), HexHandle(7)}});
  EXPECT_EQ(numbers.number(7), 70u);
  // The successor of a hex without a number has none either.
  carry_numbers_to_successors(numbers, Pairs{{HexHandle(3), HexHandle(8)}});
  EXPECT_FALSE(numbers.covers(8));
}

TEST(FileNumbers, ConsecutiveNumbersGetAListThatKeepsTheRestAsTheyWere) {
  // Gmsh tags 1, 2, 3 of a 3-hex file without a list: position 1 (tag 2) replaced by position 4, position 3
  // made new.
  FileNumbers numbers{"element", 1, {}, 3};
  carry_numbers_to_successors(numbers, Pairs{{HexHandle(1), HexHandle(4)}});
  EXPECT_EQ(numbers.numbers, (std::vector<std::uint64_t>{1, 2, 3, FileNumbers::none, 2}));
  EXPECT_FALSE(numbers.covers(3));
}

TEST(FileNumbers, NothingToCarryWithoutANounOrAPair) {
  FileNumbers unnamed{"", 1, {}};
  carry_numbers_to_successors(unnamed, Pairs{{HexHandle(0), HexHandle(3)}});
  EXPECT_TRUE(unnamed.numbers.empty());
  FileNumbers consecutive{"element", 1, {}};
  carry_numbers_to_successors(consecutive, Pairs{});
  EXPECT_TRUE(consecutive.numbers.empty());
}

}  // namespace
}  // namespace hexdual
