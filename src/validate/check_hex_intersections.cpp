// Two hexes of a cell complex meet in nothing, one vertex, one shared edge or one shared quad. For each
// hex, the hexes after it that share a corner are gathered from the vertex -> hex index; their shared
// corners, as a mask of local corners in each hex, must be one corner, the two ends of a reference edge of
// both that one edge entity of both joins, or the four corners of a face of both that is the same quad.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "hexdual/topology/hex_reference_element.h"
#include "validate_checks.h"

namespace hexdual::validation {

namespace {

using CornerMask = std::uint32_t;  // bit c: local corner c

constexpr std::array<CornerMask, 6> face_masks() {
  std::array<CornerMask, 6> masks{};
  for (int f = 0; f < 6; ++f)
    for (int c : reference_hex::face_corners[f]) masks[f] |= CornerMask{1} << c;
  return masks;
}

constexpr std::array<CornerMask, 12> edge_masks() {
  std::array<CornerMask, 12> masks{};
  for (int e = 0; e < 12; ++e)
    masks[e] = (CornerMask{1} << reference_hex::edge_corners[e][0]) | (CornerMask{1} << reference_hex::edge_corners[e][1]);
  return masks;
}

template <std::size_t N>
int index_of(const std::array<CornerMask, N>& masks, CornerMask mask) {
  for (std::size_t i = 0; i < N; ++i)
    if (masks[i] == mask) return static_cast<int>(i);
  return -1;
}

CornerMask mask_in(const HexTopology& t, HexHandle h, const std::vector<VertexHandle>& vertices) {
  const auto corners = t.hex_vertices(h);
  CornerMask mask = 0;
  for (VertexHandle v : vertices)
    for (int c = 0; c < 8; ++c)
      if (corners[c] == v) mask |= CornerMask{1} << c;
  return mask;
}

/// The edge entities joining the ends of a reference edge: at most one side of each of the hex's two
/// faces there (a quad's 4 vertices are distinct, so it has at most one side on a pair of them).
struct EdgeEntities {
  std::array<EdgeHandle, 2> edges;
  int count = 0;
  [[nodiscard]] bool contains(EdgeHandle e) const { return (count > 0 && edges[0] == e) || (count > 1 && edges[1] == e); }
};

/// The edge entities joining the ends of reference edge r, as the sides of h's two faces at r.
EdgeEntities edge_entities(const HexTopology& t, HexHandle h, int r) {
  static constexpr auto faces = face_masks();
  static constexpr auto edges = edge_masks();
  const auto corners = t.hex_vertices(h);
  const VertexHandle a = corners[reference_hex::edge_corners[r][0]];
  const VertexHandle b = corners[reference_hex::edge_corners[r][1]];
  EdgeEntities result;
  for (int f = 0; f < 6; ++f) {
    if ((faces[f] & edges[r]) != edges[r]) continue;
    for (EdgeHandle e : t.quad_edges(t.hex_quads(h)[f])) {
      const auto ends = t.edge_vertices(e);
      if (((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) && result.count < 2)
        result.edges[static_cast<std::size_t>(result.count++)] = e;
    }
  }
  return result;
}

bool share_edge_entity(const HexTopology& t, HexHandle h1, int r1, HexHandle h2, int r2) {
  const EdgeEntities first = edge_entities(t, h1, r1);
  const EdgeEntities second = edge_entities(t, h2, r2);
  for (int i = 0; i < first.count; ++i)
    if (second.contains(first.edges[static_cast<std::size_t>(i)])) return true;
  return false;
}

bool meet_properly(const HexTopology& t, HexHandle h1, CornerMask mask1, HexHandle h2, CornerMask mask2) {
  static constexpr auto faces = face_masks();
  static constexpr auto edges = edge_masks();
  switch (std::popcount(mask1)) {
    case 1: return true;
    case 2: {
      const int r1 = index_of(edges, mask1);
      const int r2 = index_of(edges, mask2);
      return r1 >= 0 && r2 >= 0 && share_edge_entity(t, h1, r1, h2, r2);
    }
    case 4: {
      const int f1 = index_of(faces, mask1);
      const int f2 = index_of(faces, mask2);
      return f1 >= 0 && f2 >= 0 && t.hex_quads(h1)[f1] == t.hex_quads(h2)[f2];
    }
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

/// (neighbour << 3) | local corner in h, for each later hex sharing corner c of h; sorted.
void gather_later_neighbours(const HexTopology& t, const VertexHexIndex& index, HexHandle h,
                             std::vector<std::uint64_t>& entries) {
  entries.clear();
  const auto corners = t.hex_vertices(h);
  for (int c = 0; c < 8; ++c)
    for (HexHandle other : index.hexes_at(corners[c]))
      if (other > h) entries.push_back((std::uint64_t{other.index()} << 3) | static_cast<std::uint64_t>(c));
  std::ranges::sort(entries);
}

}  // namespace

void check_hex_intersections(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink) {
  std::vector<std::uint64_t> entries;
  std::vector<VertexHandle> shared;
  for (HexHandle h1 : topology.hexes()) {
    gather_later_neighbours(topology, index, h1, entries);
    const auto corners = topology.hex_vertices(h1);
    for (std::size_t begin = 0; begin < entries.size();) {
      const HexHandle h2(static_cast<std::uint32_t>(entries[begin] >> 3));
      CornerMask mask1 = 0;
      shared.clear();
      std::size_t end = begin;
      for (; end < entries.size() && (entries[end] >> 3) == h2.index(); ++end) {
        const int c = static_cast<int>(entries[end] & 7u);
        mask1 |= CornerMask{1} << c;
        shared.push_back(corners[c]);
      }
      if (!meet_properly(topology, h1, mask1, h2, mask_in(topology, h2, shared)))
        report_improper_meeting(sink, h1, h2, shared);
      begin = end;
    }
  }
}

}  // namespace hexdual::validation
