// HugePageArena: allocations are aligned, disjoint and usable; a request bigger than the first block gets
// a block of its own; pmr containers work on it.
#include "hexdual/topology/huge_page_arena.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace hexdual {
namespace {

TEST(HugePageArena, AllocationsAreAlignedDisjointAndWritable) {
  HugePageArena arena(1000);
  std::vector<std::pair<std::byte*, std::size_t>> taken;
  for (std::size_t i = 1; i <= 300; ++i) {
    const std::size_t bytes = 1 + (i * 37) % 5000;
    const std::size_t alignment = std::size_t{1} << (i % 7);  // 1 ... 64
    auto* p = static_cast<std::byte*>(arena.allocate(bytes, alignment));
    ASSERT_EQ(reinterpret_cast<std::uintptr_t>(p) % alignment, 0u) << i;
    std::memset(p, static_cast<int>(i), bytes);
    taken.emplace_back(p, bytes);
  }
  std::sort(taken.begin(), taken.end());
  for (std::size_t i = 1; i < taken.size(); ++i) EXPECT_LE(taken[i - 1].first + taken[i - 1].second, taken[i].first);
}

TEST(HugePageArena, ABigRequestGetsABlockOfItsOwn) {
  HugePageArena arena(4096);
  const std::size_t first = arena.reserved_bytes();
  EXPECT_EQ(first, 0u);  // nothing taken before the first request
  const std::size_t big = std::size_t{5} << 20;
  auto* p = static_cast<std::byte*>(arena.allocate(big, 8));
  std::memset(p, 1, big);
  EXPECT_GE(arena.reserved_bytes(), big);
  arena.deallocate(p, big, 8);  // a no-op, but legal
}

TEST(HugePageArena, HoldsPmrVectors) {
  HugePageArena arena(1 << 16);
  std::pmr::vector<int> a(&arena);
  std::pmr::vector<int> b(&arena);
  for (int i = 0; i < 10000; ++i) {
    a.push_back(i);
    b.push_back(-i);
  }
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a[i] + b[i], 0);
  const std::vector<int> copy(a.begin(), a.end());
  EXPECT_EQ(copy.back(), 9999);
}

}  // namespace
}  // namespace hexdual
