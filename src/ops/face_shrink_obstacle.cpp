#include "hexdual/ops/face_shrink_obstacle.h"

#include <algorithm>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

// The corner of hex h next to its corner u that is not a corner of F: where the edge from u leaves F.
VertexHandle beyond_face(const HexTopology& t, HexHandle h, VertexHandle u, std::span<const VertexHandle> f) {
  const auto corners = t.hex_vertices(h);
  const auto c = std::ranges::find(corners, u);
  if (c == corners.end()) return {};
  for (int n : reference_hex::corner_neighbours[static_cast<std::size_t>(c - corners.begin())])
    if (std::ranges::find(f, corners[n]) == f.end()) return corners[n];
  return {};
}

// Around an interior edge, the quads and hexes alternate: as many hexes as quads.
bool is_interior_edge_with_three_hexes(const HexTopology& t, EdgeHandle e) {
  const auto quads = t.quads_at_edge(e);
  return quads.size() <= 3 && std::ranges::none_of(quads, [&](QuadHandle q) { return t.is_boundary(q); });
}

EdgeHandle edge_between(const HexTopology& t, VertexHandle u, VertexHandle w) {
  return w.is_valid() ? t.find_edge(u, w) : EdgeHandle{};
}

}  // namespace

FaceShrinkObstacle face_shrink_obstacle(const HexMesh& mesh, QuadHandle f) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(f)) return {};
  const auto hexes = t.quad_hexes(f);
  if (!hexes[0].is_valid() || !hexes[1].is_valid() || hexes[0] == hexes[1]) return {};
  for (EdgeHandle e : t.quad_edges(f))
    if (is_interior_edge_with_three_hexes(t, e)) return {FaceShrinkObstacle::Kind::valence_three_edge, e, {}};
  const auto corners = t.quad_vertices(f);
  for (VertexHandle u : corners) {
    const EdgeHandle up = edge_between(t, u, beyond_face(t, hexes[0], u, corners));
    const EdgeHandle down = edge_between(t, u, beyond_face(t, hexes[1], u, corners));
    if (!up.is_valid() || !down.is_valid()) continue;
    for (QuadHandle q : t.quads_at_edge(up))
      if (std::ranges::find(t.quad_edges(q), down) != t.quad_edges(q).end())
        return {FaceShrinkObstacle::Kind::doubled_corner, {}, u};
  }
  return {};
}

std::string describe(const FaceShrinkObstacle& obstacle) {
  switch (obstacle.kind) {
    case FaceShrinkObstacle::Kind::valence_three_edge:
      return "edge " + std::to_string(obstacle.edge.index()) +
             " of the quad has 3 hexes: after the face shrink two hexes share both faces at it, and no geometry "
             "makes both valid";
    case FaceShrinkObstacle::Kind::doubled_corner:
      return "at vertex " + std::to_string(obstacle.corner.index()) +
             " a quad already spans the edges the face shrink's new quad would span (an earlier face shrink's): "
             "no geometry makes every hex there valid";
    case FaceShrinkObstacle::Kind::none:
      break;
  }
  return "no obstacle";
}

}  // namespace hexdual
