// Cell-complex checks by vertex set: in a cell complex no two edges, quads or hexes have the same vertices,
// and no face's vertex set bounds more than two hexes. Entities are sorted by their sorted vertex sets
// (bucketed by smallest vertex, so in linear time), then scanned once.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "validate_checks.h"

namespace hexdual::validation {

namespace {

template <std::size_t N>
struct Keyed {
  std::array<std::uint32_t, N> vertices;  // sorted
  std::uint32_t entity;
  auto operator<=>(const Keyed&) const = default;
};

template <std::size_t N, class H, class Range, class VerticesOf>
std::vector<Keyed<N>> vertex_set_keys(Range range, std::size_t count, VerticesOf vertices_of) {
  std::vector<Keyed<N>> keys;
  keys.reserve(count);
  for (H h : range) {
    Keyed<N> key{{}, h.index()};
    const auto v = vertices_of(h);
    for (std::size_t i = 0; i < N; ++i) key.vertices[i] = v[i].index();
    std::ranges::sort(key.vertices);
    keys.push_back(key);
  }
  return keys;
}

/// Sorts the keys by vertex set: a counting sort on the smallest vertex, then a sort within each bucket,
/// which holds only the handful of entities whose smallest vertex that is.
template <std::size_t N>
void sort_by_vertex_set(std::vector<Keyed<N>>& keys, std::uint32_t vertex_capacity) {
  std::vector<std::uint32_t> offsets(std::size_t{vertex_capacity} + 1, 0);
  for (const Keyed<N>& key : keys) ++offsets[key.vertices[0] + 1];
  for (std::size_t v = 1; v < offsets.size(); ++v) offsets[v] += offsets[v - 1];
  std::vector<Keyed<N>> sorted(keys.size());
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (const Keyed<N>& key : keys) sorted[fill[key.vertices[0]]++] = key;
  for (std::size_t v = 0; v + 1 < offsets.size(); ++v)
    if (offsets[v + 1] - offsets[v] > 1) std::sort(sorted.begin() + offsets[v], sorted.begin() + offsets[v + 1]);
  keys = std::move(sorted);
}

/// Calls on_group(first, last) for each run of two or more keys with the same vertex set.
template <std::size_t N, class OnGroup>
void for_each_shared_set(const std::vector<Keyed<N>>& keys, OnGroup on_group) {
  for (std::size_t begin = 0; begin < keys.size();) {
    std::size_t end = begin + 1;
    while (end < keys.size() && keys[end].vertices == keys[begin].vertices) ++end;
    if (end - begin > 1) on_group(begin, end);
    begin = end;
  }
}

template <class H, std::size_t N>
std::vector<H> handles_in(const std::vector<Keyed<N>>& keys, std::size_t begin, std::size_t end) {
  std::vector<H> result;
  for (std::size_t i = begin; i < end; ++i) result.emplace_back(keys[i].entity);
  return result;
}

template <class H>
std::string names(const std::vector<H>& handles) {
  std::string result;
  for (std::size_t i = 0; i < handles.size(); ++i) result += (i == 0 ? "" : i + 1 == handles.size() ? " and " : ", ") + name(handles[i]);
  return result;
}

void check_edges(const HexTopology& t, FindingSink& sink) {
  auto keys = vertex_set_keys<2, EdgeHandle>(t.edges(), t.num_edges(), [&](EdgeHandle e) { return t.edge_vertices(e); });
  sort_by_vertex_set(keys, t.vertex_capacity());
  for_each_shared_set(keys, [&](std::size_t begin, std::size_t end) {
    sink.report("edges-share-identical-vertices", Severity::error, [&](Finding& f) {
      f.edges = handles_in<EdgeHandle>(keys, begin, end);
      f.vertices = {VertexHandle(keys[begin].vertices[0]), VertexHandle(keys[begin].vertices[1])};
      f.message = names(f.edges) + " join the same two vertices (" + names(f.vertices) + ")";
    });
  });
}

void check_quads(const HexTopology& t, FindingSink& sink) {
  auto keys = vertex_set_keys<4, QuadHandle>(t.quads(), t.num_quads(), [&](QuadHandle q) { return t.quad_vertices(q); });
  sort_by_vertex_set(keys, t.vertex_capacity());
  for_each_shared_set(keys, [&](std::size_t begin, std::size_t end) {
    const std::vector<QuadHandle> quads = handles_in<QuadHandle>(keys, begin, end);
    sink.report("quads-share-identical-vertices", Severity::error, [&](Finding& f) {
      f.quads = quads;
      f.message = names(quads) + " have the same four vertices";
    });
    std::vector<HexHandle> hexes;
    for (QuadHandle q : quads)
      for (HexHandle h : t.quad_hexes(q))
        if (h.is_valid()) hexes.push_back(h);
    if (hexes.size() > 2)
      sink.report("face-on-more-than-two-hexes", Severity::error, [&](Finding& f) {
        f.quads = quads;
        f.hexes = hexes;
        f.message = "the vertex set of " + names(quads) + " bounds " + std::to_string(hexes.size()) + " hexes (" +
                    names(hexes) + ")";
      });
  });
}

void check_hexes(const HexTopology& t, FindingSink& sink) {
  auto keys = vertex_set_keys<8, HexHandle>(t.hexes(), t.num_hexes(), [&](HexHandle h) { return t.hex_vertices(h); });
  sort_by_vertex_set(keys, t.vertex_capacity());
  for_each_shared_set(keys, [&](std::size_t begin, std::size_t end) {
    sink.report("hexes-share-identical-vertices", Severity::error, [&](Finding& f) {
      f.hexes = handles_in<HexHandle>(keys, begin, end);
      f.message = names(f.hexes) + " have the same eight vertices";
    });
  });
}

}  // namespace

void check_identical_vertex_sets(const HexTopology& topology, FindingSink& sink) {
  check_edges(topology, sink);
  check_quads(topology, sink);
  check_hexes(topology, sink);
}

}  // namespace hexdual::validation
