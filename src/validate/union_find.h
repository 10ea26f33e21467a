// UnionFind (internal to validate): disjoint sets over 0..n-1 with path halving and union by size.
#pragma once

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace hexdual::validation {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) { reset(n); }

  /// Starts over with n singletons, reusing the storage (for many small local problems).
  void reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0u);
    size_.assign(n, 1);
  }

  /// Adds a singleton and returns it (for a union-find that grows as a search meets new elements).
  std::uint32_t add() {
    parent_.push_back(static_cast<std::uint32_t>(parent_.size()));
    size_.push_back(1);
    return parent_.back();
  }

  [[nodiscard]] std::size_t size() const { return parent_.size(); }

  /// The number of disjoint sets.
  [[nodiscard]] std::size_t num_sets() const {
    std::size_t count = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) count += parent_[i] == i;
    return count;
  }

  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  /// Joins the sets of a and b; true when they were apart.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

}  // namespace hexdual::validation
