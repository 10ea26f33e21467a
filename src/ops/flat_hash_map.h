// FlatHashMap, FlatHashSet (internal to ops): hash containers for the few hundred entities an operation
// plans with, over tsl::ordered_map / tsl::ordered_set (Debian's libtsl-ordered-map-dev): open addressing
// over one bucket array, entries in a vector in insertion order, no allocation per entry. A lookup costs a
// hash and a probe or two, where a std::map costs a pointer chase per level and an allocation per insert.
// Keys are handles or 64-bit integers. Iteration is in insertion order; sort where an order matters
// (sorted_keys). This wrapper only fixes the hash (the tables mask the hash's low bits, so keys are mixed
// first) and gives the pointer-returning interface open_collapse.cpp uses.
#pragma once

#include <tsl/ordered_map.h>
#include <tsl/ordered_set.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual::ops_detail {

inline std::uint64_t hash_key(std::uint64_t k) { return k; }
template <class Tag>
std::uint64_t hash_key(Handle<Tag> h) {
  return h.index();
}

/// Fibonacci hashing, folded so that the low bits depend on every bit of the key.
struct MixedHash {
  template <class K>
  std::size_t operator()(const K& k) const noexcept {
    const std::uint64_t h = hash_key(k) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(h ^ (h >> 32U));
  }
};

// Sparser than the tables' default (0.75), so probes stay short, and sized at once for a typical plan's
// few dozen entries, so they rarely grow (together a third faster than the defaults on ops_bench's OC).
inline constexpr float max_load = 0.5F;
inline constexpr std::size_t initial_entries = 32;

template <class K, class V>
class FlatHashMap {
 public:
  using value_type = std::pair<K, V>;

  FlatHashMap() {
    map_.max_load_factor(max_load);
    map_.reserve(initial_entries);
  }

  [[nodiscard]] V* find(const K& k) {
    auto it = map_.find(k);
    return it == map_.end() ? nullptr : &it.value();
  }
  [[nodiscard]] const V* find(const K& k) const {
    const auto it = map_.find(k);
    return it == map_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] bool contains(const K& k) const { return map_.count(k) != 0; }
  /// Inserts (k, v) unless k is present; the value held, and whether it was inserted.
  std::pair<V*, bool> try_emplace(const K& k, V v = V{}) {
    auto [it, inserted] = map_.try_emplace(k, std::move(v));
    return {&it.value(), inserted};
  }
  V& operator[](const K& k) { return map_[k]; }
  /// Throws std::out_of_range when k is absent.
  [[nodiscard]] const V& at(const K& k) const { return map_.at(k); }
  [[nodiscard]] std::size_t size() const { return map_.size(); }
  [[nodiscard]] bool empty() const { return map_.empty(); }
  /// The entries in insertion order.
  [[nodiscard]] auto begin() const { return map_.begin(); }
  [[nodiscard]] auto end() const { return map_.end(); }
  /// The keys, sorted.
  [[nodiscard]] std::vector<K> sorted_keys() const {
    std::vector<K> keys;
    keys.reserve(map_.size());
    for (const auto& entry : map_) keys.push_back(entry.first);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

 private:
  tsl::ordered_map<K, V, MixedHash, std::equal_to<K>, std::allocator<value_type>, std::vector<value_type>> map_;
};

template <class K>
class FlatHashSet {
 public:
  FlatHashSet() {
    set_.max_load_factor(max_load);
    set_.reserve(initial_entries);
  }

  [[nodiscard]] bool contains(const K& k) const { return set_.count(k) != 0; }
  /// True when k was not there.
  bool insert(const K& k) { return set_.insert(k).second; }
  [[nodiscard]] std::size_t size() const { return set_.size(); }
  [[nodiscard]] bool empty() const { return set_.empty(); }
  /// The keys in insertion order.
  [[nodiscard]] auto begin() const { return set_.begin(); }
  [[nodiscard]] auto end() const { return set_.end(); }
  [[nodiscard]] std::vector<K> sorted_keys() const {
    std::vector<K> keys(set_.begin(), set_.end());
    std::sort(keys.begin(), keys.end());
    return keys;
  }

 private:
  tsl::ordered_set<K, MixedHash, std::equal_to<K>, std::allocator<K>, std::vector<K>> set_;
};

}  // namespace hexdual::ops_detail
