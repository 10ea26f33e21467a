#include "hexdual/ops/local_build.h"

#include <stdexcept>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual::ops_detail {

EdgeHandle edge_joining(const HexTopology& t, std::span<const EdgeHandle> candidates, VertexHandle a,
                        VertexHandle b) {
  for (EdgeHandle e : candidates) {
    const auto ends = t.edge_vertices(e);
    if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) return e;
  }
  return EdgeHandle();
}

QuadHandle quad_on_face(const HexTopology& t, std::span<const QuadHandle> candidates,
                        const std::array<VertexHandle, 8>& corners, int face) {
  std::array<VertexHandle, 4> cycle;
  for (int i = 0; i < 4; ++i) cycle[i] = corners[reference_hex::face_corners[face][i]];
  for (QuadHandle q : candidates)
    if (same_cycle(t.quad_vertices(q), cycle)) return q;
  return QuadHandle();
}

std::array<QuadHandle, 6> quads_of_hex(const HexTopology& t, std::span<const QuadHandle> candidates,
                                       const std::array<VertexHandle, 8>& corners) {
  std::array<QuadHandle, 6> quads;
  for (int f = 0; f < 6; ++f) {
    quads[f] = quad_on_face(t, candidates, corners, f);
    // Reaching this is a bug in an operation: its preconditions were checked before any edit.
    if (!quads[f].is_valid()) throw std::logic_error("quads_of_hex: no candidate quad for a face");
  }
  return quads;
}

std::array<VertexHandle, 8> corners_on_face(const HexTopology& t, HexHandle h, int face) {
  const auto corners = t.hex_vertices(h);
  const auto frame = reference_hex::frame_on_face(face);
  std::array<VertexHandle, 8> result;
  for (int i = 0; i < 8; ++i) result[i] = corners[frame[i]];
  return result;
}

QuadHandle add_quad_on(HexMesh& mesh, TopologyChange& change, std::span<const EdgeHandle> edges,
                       const std::array<VertexHandle, 4>& cycle) {
  std::array<EdgeHandle, 4> sides;
  for (int i = 0; i < 4; ++i) {
    sides[i] = edge_joining(mesh.topology(), edges, cycle[i], cycle[(i + 1) % 4]);
    if (!sides[i].is_valid()) throw std::logic_error("add_quad_on: no candidate edge for a side");
  }
  const QuadHandle q = mesh.add_quad(cycle, sides);
  change.created_quads.push_back(q);
  return q;
}

EdgeHandle add_edge_recorded(HexMesh& mesh, TopologyChange& change, VertexHandle a, VertexHandle b) {
  const EdgeHandle e = mesh.add_edge(a, b);
  change.created_edges.push_back(e);
  return e;
}

}  // namespace hexdual::ops_detail
