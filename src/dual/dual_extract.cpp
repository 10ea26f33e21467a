#include "dual_extract.h"

#include <algorithm>
#include <deque>
#include <span>
#include <unordered_map>
#include <unordered_set>

namespace hexdual::dual_detail {

std::array<EdgeHandle, 3> hex_direction_edges(const HexTopology& topology, HexHandle h) {
  const auto corners = topology.hex_vertices(h);
  const QuadHandle bottom = topology.hex_quads(h)[4];
  const QuadHandle side = topology.hex_quads(h)[0];  // corners 0, 4, 7, 3
  const auto on_bottom = [&](VertexHandle v) { return v == corners[0] || v == corners[3]; };
  const auto side_edges = topology.quad_edges(side);
  EdgeHandle vertical = side_edges[0];
  if (on_bottom(topology.quad_vertex(side, 0)) == on_bottom(topology.quad_vertex(side, 1))) vertical = side_edges[1];
  const auto bottom_edges = topology.quad_edges(bottom);
  return {bottom_edges[0], bottom_edges[1], vertical};
}

void walk_chord(const HexTopology& topology, QuadHandle start, HexHandle h, Chord& chord, std::size_t limit) {
  QuadHandle current = start;
  chord.quads.push_back(start);
  while (chord.quads.size() <= limit) {
    chord.hexes.push_back(h);
    const QuadHandle next = topology.opposite_quad(h, current);
    if (next == start) {
      chord.closed = true;
      return;
    }
    chord.quads.push_back(next);
    const HexHandle beyond = topology.other_hex(next, h);
    if (!beyond.is_valid()) return;
    current = next;
    h = beyond;
  }
}

namespace {

bool has_repeated_hex(std::span<const HexHandle> chord_hexes) {
  std::vector<HexHandle> hexes(chord_hexes.begin(), chord_hexes.end());
  std::sort(hexes.begin(), hexes.end());
  return std::adjacent_find(hexes.begin(), hexes.end()) != hexes.end();
}

QuadHandle smallest(std::span<const QuadHandle> quads) { return *std::min_element(quads.begin(), quads.end()); }

}  // namespace

Chord extract_chord(const HexTopology& topology, QuadHandle q) {
  const std::size_t limit = topology.quad_capacity();
  const auto hexes = topology.quad_hexes(q);
  Chord probe;
  walk_chord(topology, q, hexes[0], probe, limit);
  QuadHandle start = q;
  if (probe.closed) {
    start = smallest(probe.quads);
  } else if (!hexes[1].is_valid()) {
    start = std::min(q, probe.quads.back());
  } else {
    Chord other;
    walk_chord(topology, q, hexes[1], other, limit);
    start = std::min(probe.quads.back(), other.quads.back());
  }
  Chord chord;
  walk_chord(topology, start, topology.quad_hexes(start)[0], chord, limit);
  chord.self_intersecting = has_repeated_hex(chord.hexes);
  return chord;
}

namespace {

/// Union-find over a few keys, for the boundary loops of one sheet.
class SmallUnionFind {
 public:
  std::uint32_t find(std::uint64_t key) {
    auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(parent_.size()));
    if (inserted) parent_.push_back(it->second);
    std::uint32_t x = it->second;
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint64_t a, std::uint64_t b) {
    const std::uint32_t ra = find(a);
    const std::uint32_t rb = find(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }
  [[nodiscard]] int components() const {
    int count = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) count += parent_[i] == i;
    return count;
  }

 private:
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
  std::vector<std::uint32_t> parent_;
};

std::uint64_t node_key(QuadHandle q, int pair) { return 2 * std::uint64_t{q.index()} + static_cast<unsigned>(pair); }

}  // namespace

Sheet extract_sheet(const HexTopology& topology, EdgeHandle seed) {
  Sheet sheet;
  // Walk the sheet, giving each edge a direction (relative to its reference direction) as we go.
  std::unordered_map<std::uint32_t, std::uint8_t> direction{{seed.index(), 0}};
  std::unordered_set<std::uint32_t> quad_set;
  std::deque<EdgeHandle> queue{seed};
  while (!queue.empty()) {
    const EdgeHandle e = queue.front();
    queue.pop_front();
    sheet.edges.push_back(e);
    const std::uint8_t d = direction.at(e.index());
    for (QuadHandle q : topology.quads_at_edge(e)) {
      quad_set.insert(q.index());
      const int i = topology.local_edge(q, e);
      const EdgeHandle opposite = topology.quad_edges(q)[(i + 2) % 4];
      const std::uint8_t wanted = d ^ pair_parity(topology.quad_vertices(q), i % 2);
      auto [it, inserted] = direction.try_emplace(opposite.index(), wanted);
      if (inserted) queue.push_back(opposite);
      else if (it->second != wanted) sheet.orientable = false;
    }
  }
  std::sort(sheet.edges.begin(), sheet.edges.end());
  const auto in_sheet = [&](EdgeHandle e) { return direction.contains(e.index()); };

  long long vertices = 0;
  long long edges = 0;
  SmallUnionFind loops;
  std::unordered_set<std::uint32_t> candidate_hexes;
  for (std::uint32_t qi : quad_set) {
    const QuadHandle q(qi);
    sheet.quads.push_back(q);
    const auto sides = topology.quad_edges(q);
    const bool boundary = topology.is_boundary(q);
    for (int p = 0; p < 2; ++p) {
      if (!in_sheet(sides[p])) continue;
      ++edges;
      if (boundary) {
        ++vertices;
        loops.find(node_key(q, p));
      }
    }
    for (HexHandle h : topology.quad_hexes(q))
      if (h.is_valid()) candidate_hexes.insert(h.index());
  }
  std::sort(sheet.quads.begin(), sheet.quads.end());

  for (std::uint32_t hi : candidate_hexes) {
    const HexHandle h(hi);
    int directions = 0;
    for (EdgeHandle e : hex_direction_edges(topology, h)) directions += in_sheet(e);
    vertices += directions;
    if (directions > 0) sheet.hexes.push_back(h);
    if (directions > 1) sheet.self_intersecting = true;
  }
  std::sort(sheet.hexes.begin(), sheet.hexes.end());

  std::unordered_map<std::uint32_t, int> edges_at_vertex;
  for (EdgeHandle e : sheet.edges) {
    for (VertexHandle v : topology.edge_vertices(e))
      if (++edges_at_vertex[v.index()] > 1) sheet.self_touching = true;
    std::uint64_t first_node = 0;
    bool boundary_edge = false;
    for (QuadHandle q : topology.quads_at_edge(e)) {
      if (!topology.is_boundary(q)) continue;
      const std::uint64_t node = node_key(q, topology.local_edge(q, e) % 2);
      if (boundary_edge) loops.unite(first_node, node);
      else first_node = node;
      boundary_edge = true;
    }
    edges += boundary_edge;
  }
  sheet.meets_boundary = loops.components() > 0;
  sheet.boundary_loops = loops.components();
  sheet.euler_characteristic = vertices - edges + static_cast<long long>(sheet.edges.size());
  return sheet;
}

}  // namespace hexdual::dual_detail
