#include "hex_edges_checked.h"

#include <algorithm>
#include <string>

#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

EdgeHandle side_joining(const HexTopology& t, QuadHandle q, VertexHandle a, VertexHandle b) {
  const auto corners = t.quad_vertices(q);
  for (int i = 0; i < 4; ++i) {
    const VertexHandle from = corners[i];
    const VertexHandle to = corners[(i + 1) % 4];
    if ((from == a && to == b) || (from == b && to == a)) return t.quad_edges(q)[i];
  }
  return EdgeHandle();
}

std::array<EdgeHandle, 12> hex_edges_checked(const HexTopology& t, HexHandle h, const char* operation) {
  const auto corners = t.hex_vertices(h);
  const auto faces = t.hex_quads(h);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < i; ++j)
      if (corners[i] == corners[j])
        throw OperationError(operation, "distinct-corners",
                             entity_name("hex", h) + " has " + entity_name("vertex", corners[i]) + " at two corners");
  std::array<EdgeHandle, 12> edges;
  for (int k = 0; k < 12; ++k) {
    const auto [a, b] = reference_hex::edge_corners[k];
    for (int f = 0; f < 6; ++f) {
      const auto& face = reference_hex::face_corners[f];
      if (std::find(face.begin(), face.end(), a) == face.end() || std::find(face.begin(), face.end(), b) == face.end())
        continue;
      const EdgeHandle side = side_joining(t, faces[f], corners[a], corners[b]);
      if (!side.is_valid() || (edges[k].is_valid() && side != edges[k]))
        throw OperationError(operation, "hex-faces-share-edges",
                             entity_name("hex", h) + ": its two faces at corners " + std::to_string(a) + " and " +
                                 std::to_string(b) + " do not share one edge there");
      edges[k] = side;
    }
  }
  return edges;
}

}  // namespace hexdual
