#include <algorithm>

#include "validate_checks.h"

namespace hexdual::validation {

VertexHexIndex::VertexHexIndex(const HexTopology& topology) : offsets_(topology.vertex_capacity() + 1, 0) {
  for (HexHandle h : topology.hexes())
    for (VertexHandle v : topology.hex_vertices(h)) ++offsets_[v.index() + 1];
  for (std::size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
  hexes_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (HexHandle h : topology.hexes())
    for (VertexHandle v : topology.hex_vertices(h)) hexes_[fill[v.index()]++] = h;
  // Hexes were visited in increasing order, so each row is sorted; drop a hex that repeats a corner.
  std::uint32_t out = 0;
  for (std::size_t v = 0; v + 1 < offsets_.size(); ++v) {
    const auto begin = hexes_.begin() + offsets_[v];
    const auto last = std::unique(begin, hexes_.begin() + offsets_[v + 1]);
    offsets_[v] = out;
    out = static_cast<std::uint32_t>(std::copy(begin, last, hexes_.begin() + out) - hexes_.begin());
  }
  offsets_.back() = out;
  hexes_.resize(out);
}

}  // namespace hexdual::validation
