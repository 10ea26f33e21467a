// Two hexes of a cell complex meet in nothing, one vertex, one shared edge or one shared quad. For each
// hex, the hexes after it that share a corner are gathered from the vertex -> hex index; their shared
// corners must be exactly one vertex, the two ends of an edge entity both use, or the four corners of a
// quad entity both have as a face.
#include <algorithm>
#include <array>
#include <iterator>
#include <utility>
#include <vector>

#include "hexdual/topology/hex_reference_element.h"
#include "validate_checks.h"

namespace hexdual::validation {

namespace {

int local_corner(const HexTopology& t, HexHandle h, VertexHandle v) {
  const auto corners = t.hex_vertices(h);
  for (int c = 0; c < 8; ++c)
    if (corners[c] == v) return c;
  return -1;
}

/// The local face whose corners are exactly `vertices` (4 of them), or -1.
int local_face_on(const HexTopology& t, HexHandle h, std::vector<VertexHandle> vertices) {
  std::ranges::sort(vertices);
  for (int f = 0; f < 6; ++f) {
    std::array<VertexHandle, 4> face = hex_face_vertices(t, h, f);
    std::ranges::sort(face);
    if (std::ranges::equal(face, vertices)) return f;
  }
  return -1;
}

/// The edge entities among h's quad sides that join a and b.
std::vector<EdgeHandle> edges_joining(const HexTopology& t, HexHandle h, VertexHandle a, VertexHandle b) {
  std::vector<EdgeHandle> result;
  for (QuadHandle q : t.hex_quads(h))
    for (EdgeHandle e : t.quad_edges(q)) {
      const auto ends = t.edge_vertices(e);
      if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) result.push_back(e);
    }
  std::ranges::sort(result);
  return result;
}

bool is_reference_edge(int a, int b) {
  for (const auto& edge : reference_hex::edge_corners)
    if ((edge[0] == a && edge[1] == b) || (edge[0] == b && edge[1] == a)) return true;
  return false;
}

bool meet_in_shared_edge(const HexTopology& t, HexHandle h1, HexHandle h2, VertexHandle a, VertexHandle b) {
  if (!is_reference_edge(local_corner(t, h1, a), local_corner(t, h1, b))) return false;
  if (!is_reference_edge(local_corner(t, h2, a), local_corner(t, h2, b))) return false;
  const std::vector<EdgeHandle> in_first = edges_joining(t, h1, a, b);
  const std::vector<EdgeHandle> in_second = edges_joining(t, h2, a, b);
  std::vector<EdgeHandle> common;
  std::ranges::set_intersection(in_first, in_second, std::back_inserter(common));
  return !common.empty();
}

bool meet_in_shared_quad(const HexTopology& t, HexHandle h1, HexHandle h2, const std::vector<VertexHandle>& shared) {
  const int f1 = local_face_on(t, h1, shared);
  const int f2 = local_face_on(t, h2, shared);
  return f1 >= 0 && f2 >= 0 && t.hex_quads(h1)[f1] == t.hex_quads(h2)[f2];
}

bool meet_properly(const HexTopology& t, HexHandle h1, HexHandle h2, const std::vector<VertexHandle>& shared) {
  switch (shared.size()) {
    case 1: return true;
    case 2: return meet_in_shared_edge(t, h1, h2, shared[0], shared[1]);
    case 4: return meet_in_shared_quad(t, h1, h2, shared);
    default: return false;
  }
}

void report_improper_meeting(FindingSink& sink, HexHandle h1, HexHandle h2, const std::vector<VertexHandle>& shared) {
  sink.report("hexes-meet-in-more-than-one-cell", Severity::error, [&](Finding& f) {
    f.hexes = {h1, h2};
    f.vertices = shared;
    f.message = name(h1) + " and " + name(h2) + " share " + std::to_string(shared.size()) +
                " vertices, which are not one vertex, one shared edge or one shared quad of both";
  });
}

}  // namespace

void check_hex_intersections(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink) {
  std::vector<std::pair<HexHandle, VertexHandle>> later_neighbours;  // (neighbour, shared corner)
  std::vector<VertexHandle> shared;
  for (HexHandle h1 : topology.hexes()) {
    later_neighbours.clear();
    for (VertexHandle v : topology.hex_vertices(h1))
      for (HexHandle h2 : index.hexes_at(v))
        if (h2 > h1) later_neighbours.emplace_back(h2, v);
    std::ranges::sort(later_neighbours);
    for (std::size_t begin = 0; begin < later_neighbours.size();) {
      const HexHandle h2 = later_neighbours[begin].first;
      shared.clear();
      std::size_t end = begin;
      for (; end < later_neighbours.size() && later_neighbours[end].first == h2; ++end)
        shared.push_back(later_neighbours[end].second);
      shared.erase(std::unique(shared.begin(), shared.end()), shared.end());
      if (!meet_properly(topology, h1, h2, shared)) report_improper_meeting(sink, h1, h2, shared);
      begin = end;
    }
  }
}

}  // namespace hexdual::validation
