// The individual checks behind validate() (internal to validate), one concern per source file, and the
// flat vertex -> hex index several of them share.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "finding_sink.h"
#include "hexdual/mesh/hex_mesh.h"

namespace hexdual::validation {

/// The hexes at each vertex, from the hexes' corner lists (each hex once per vertex, sorted), in
/// compressed rows over the vertex capacity.
class VertexHexIndex {
 public:
  explicit VertexHexIndex(const HexTopology& topology);
  [[nodiscard]] std::span<const HexHandle> hexes_at(VertexHandle v) const {
    return {hexes_.data() + offsets_[v.index()], hexes_.data() + offsets_[v.index() + 1]};
  }

 private:
  std::vector<std::uint32_t> offsets_;
  std::vector<HexHandle> hexes_;
};

/// Downward handles alive, repeated vertices, quad sides, hex faces, quad <-> hex and the upward lists.
/// Returns false when some live entity refers to a dead one, so that walking the mesh is unsafe.
bool check_incidences(const HexTopology& topology, FindingSink& sink);

/// Vertices on no edge, edges on no quad, quads on no hex.
void check_dangling(const HexTopology& topology, FindingSink& sink);

/// Edges, quads or hexes on the same vertex set; more than two hexes on one vertex set of a face.
void check_identical_vertex_sets(const HexTopology& topology, FindingSink& sink);

/// Two hexes whose closures meet in anything but one shared quad, one shared edge or one vertex.
void check_hex_intersections(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink);

/// The two hexes of an interior quad must traverse its vertex cycle in opposite directions.
void check_orientation(const HexTopology& topology, FindingSink& sink);

/// Inverted (a corner Jacobian <= 0) and degenerate hexes.
void check_geometry(const HexMesh& mesh, FindingSink& sink);

/// The boundary quads form a closed 2-manifold: 2 per boundary edge, one umbrella per boundary vertex.
void check_boundary_manifold(const HexTopology& topology, FindingSink& sink);

/// The quads at each edge form one cycle or one fan between two boundary quads.
void check_edge_manifold(const HexTopology& topology, FindingSink& sink);

/// The hexes at each vertex are connected through the quads at that vertex.
void check_vertex_manifold(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink);

}  // namespace hexdual::validation
