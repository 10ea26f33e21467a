// FlatHashMap, FlatHashSet (internal to ops): hash containers for the few hundred entities an operation
// plans with. Open addressing with linear probing over one array of slots, entries in a vector in insertion
// order, no allocation per entry: a lookup costs a multiply and a probe or two, where a std::map costs a
// pointer chase per level and an allocation per insert. Keys are handles or 64-bit integers. Iteration is in
// insertion order; sort where an order matters (sorted_keys).
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual::ops_detail {

inline std::uint64_t hash_key(std::uint64_t k) { return k; }
template <class Tag>
std::uint64_t hash_key(Handle<Tag> h) {
  return h.index();
}

/// The slots of an open-addressing table over entries held elsewhere (by index), keyed by key_of(i).
class FlatSlots {
 public:
  static constexpr std::uint32_t empty = 0xffffffffU;

  /// The entry whose key is k, or empty; equal(i) tells whether entry i has key k.
  template <class Equal>
  [[nodiscard]] std::uint32_t find(std::uint64_t hash, Equal equal) const {
    if (slots_.empty()) return empty;
    for (std::size_t s = slot(hash);; s = (s + 1) & mask_) {
      const std::uint32_t i = slots_[s];
      if (i == empty || equal(i)) return i;
    }
  }
  /// Records entry i (not present) under hash; entries must be re-added by rehash when this grows.
  template <class HashOf>
  void insert(std::uint64_t hash, std::uint32_t i, std::size_t entries, HashOf hash_of) {
    if (2 * entries > slots_.size()) {
      slots_.assign(std::max<std::size_t>(16, 2 * slots_.size()), empty);
      mask_ = slots_.size() - 1;
      shift_ = 64;
      for (std::size_t c = slots_.size(); c > 1; c >>= 1) --shift_;
      for (std::uint32_t j = 0; j < i; ++j) place(hash_of(j), j);
    }
    place(hash, i);
  }
  void clear() { slots_.clear(); }

 private:
  [[nodiscard]] std::size_t slot(std::uint64_t hash) const {
    return static_cast<std::size_t>((hash * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void place(std::uint64_t hash, std::uint32_t i) {
    std::size_t s = slot(hash);
    while (slots_[s] != empty) s = (s + 1) & mask_;
    slots_[s] = i;
  }
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

template <class K, class V>
class FlatHashMap {
 public:
  using value_type = std::pair<K, V>;

  [[nodiscard]] V* find(const K& k) {
    const std::uint32_t i = index_of(k);
    return i == FlatSlots::empty ? nullptr : &entries_[i].second;
  }
  [[nodiscard]] const V* find(const K& k) const {
    const std::uint32_t i = index_of(k);
    return i == FlatSlots::empty ? nullptr : &entries_[i].second;
  }
  [[nodiscard]] bool contains(const K& k) const { return index_of(k) != FlatSlots::empty; }
  /// Inserts (k, v) unless k is present; the value held, and whether it was inserted.
  std::pair<V*, bool> try_emplace(const K& k, V v = V{}) {
    if (V* held = find(k)) return {held, false};
    const auto i = static_cast<std::uint32_t>(entries_.size());
    entries_.emplace_back(k, std::move(v));
    slots_.insert(hash_key(k), i, entries_.size(), [&](std::uint32_t j) { return hash_key(entries_[j].first); });
    return {&entries_[i].second, true};
  }
  V& operator[](const K& k) { return *try_emplace(k).first; }
  [[nodiscard]] const V& at(const K& k) const {
    const V* v = find(k);
    if (v == nullptr) throw std::out_of_range("FlatHashMap::at: no such key");
    return *v;
  }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  /// The entries in insertion order.
  [[nodiscard]] auto begin() const { return entries_.begin(); }
  [[nodiscard]] auto end() const { return entries_.end(); }
  /// The keys, sorted.
  [[nodiscard]] std::vector<K> sorted_keys() const {
    std::vector<K> keys;
    keys.reserve(entries_.size());
    for (const auto& entry : entries_) keys.push_back(entry.first);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

 private:
  [[nodiscard]] std::uint32_t index_of(const K& k) const {
    return slots_.find(hash_key(k), [&](std::uint32_t i) { return entries_[i].first == k; });
  }
  FlatSlots slots_;
  std::vector<value_type> entries_;
};

template <class K>
class FlatHashSet {
 public:
  [[nodiscard]] bool contains(const K& k) const {
    return slots_.find(hash_key(k), [&](std::uint32_t i) { return keys_[i] == k; }) != FlatSlots::empty;
  }
  /// True when k was not there.
  bool insert(const K& k) {
    if (contains(k)) return false;
    const auto i = static_cast<std::uint32_t>(keys_.size());
    keys_.push_back(k);
    slots_.insert(hash_key(k), i, keys_.size(), [&](std::uint32_t j) { return hash_key(keys_[j]); });
    return true;
  }
  [[nodiscard]] std::size_t size() const { return keys_.size(); }
  [[nodiscard]] bool empty() const { return keys_.empty(); }
  /// The keys in insertion order.
  [[nodiscard]] auto begin() const { return keys_.begin(); }
  [[nodiscard]] auto end() const { return keys_.end(); }
  [[nodiscard]] std::vector<K> sorted_keys() const {
    std::vector<K> keys = keys_;
    std::sort(keys.begin(), keys.end());
    return keys;
  }

 private:
  FlatSlots slots_;
  std::vector<K> keys_;
};

}  // namespace hexdual::ops_detail
