// TagMap: the numbers a file gives its nodes or elements (arbitrary positive integers, Gmsh's tags,
// Abaqus's node and element numbers) to positions 0, 1, 2... in the order they were listed. Internal to
// src/io.
//
// A dense table when the numbers are nearly contiguous (the common case, a lookup is one load), else a hash
// map; either way the memory is proportional to the number of entries, never to the largest number.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hexdual::detail {

class TagMap {
 public:
  static constexpr std::uint32_t none = 0xffffffffu;

  /// Maps tags[i] to i; a tag listed twice keeps its first position and is reported by duplicate().
  void build(const std::vector<std::uint64_t>& tags) {
    const std::uint64_t largest = tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
    dense_ = largest <= 4 * tags.size() + 1024;
    table_.clear();
    sparse_.clear();
    if (dense_) table_.assign(largest + 1, none);
    for (std::size_t i = 0; i < tags.size(); ++i) {
      const auto index = static_cast<std::uint32_t>(i);
      const bool fresh = dense_ ? (table_[tags[i]] == none ? (table_[tags[i]] = index, true) : false)
                                : sparse_.emplace(tags[i], index).second;
      if (!fresh && !has_duplicate_) {
        has_duplicate_ = true;
        duplicate_ = tags[i];
      }
    }
  }
  /// Whether some tag was listed twice, and the first such tag.
  [[nodiscard]] bool has_duplicate() const { return has_duplicate_; }
  [[nodiscard]] std::uint64_t duplicate() const { return duplicate_; }
  /// The position of `tag`, or none.
  [[nodiscard]] std::uint32_t find(std::uint64_t tag) const {
    if (dense_) return tag < table_.size() ? table_[tag] : none;
    const auto found = sparse_.find(tag);
    return found == sparse_.end() ? none : found->second;
  }

 private:
  bool dense_ = true;
  std::vector<std::uint32_t> table_;
  std::unordered_map<std::uint64_t, std::uint32_t> sparse_;
  bool has_duplicate_ = false;
  std::uint64_t duplicate_ = 0;
};

}  // namespace hexdual::detail
