// Small helpers the operations share to create entities around a local configuration.
//
// They find entities only among a short list of candidates the operation already holds (never by a
// global vertex look-up), so they work in every state the kernel holds.
#pragma once

#include <array>
#include <initializer_list>
#include <span>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual::ops_detail {

/// The edge among `candidates` joining a and b; invalid when none does.
[[nodiscard]] EdgeHandle edge_joining(const HexTopology& t, std::span<const EdgeHandle> candidates, VertexHandle a,
                                      VertexHandle b);

/// The quad among `candidates` whose cycle is local face `face` of the (not yet created) hex `corners`.
[[nodiscard]] QuadHandle quad_on_face(const HexTopology& t, std::span<const QuadHandle> candidates,
                                      const std::array<VertexHandle, 8>& corners, int face);

/// The quads of a hex-to-be on `corners`, each face matched among `candidates` (see quad_on_face).
[[nodiscard]] std::array<QuadHandle, 6> quads_of_hex(const HexTopology& t, std::span<const QuadHandle> candidates,
                                                     const std::array<VertexHandle, 8>& corners);

/// The corners of hex h re-listed so that its local face `face` is the bottom (see reference_hex::frame_on_face).
[[nodiscard]] std::array<VertexHandle, 8> corners_on_face(const HexTopology& t, HexHandle h, int face);

/// Creates a quad on `cycle` whose sides are found among `edges`, and records it in `change`.
QuadHandle add_quad_on(HexMesh& mesh, TopologyChange& change, std::span<const EdgeHandle> edges,
                       const std::array<VertexHandle, 4>& cycle);

/// Creates an edge and records it in `change`.
EdgeHandle add_edge_recorded(HexMesh& mesh, TopologyChange& change, VertexHandle a, VertexHandle b);

}  // namespace hexdual::ops_detail
