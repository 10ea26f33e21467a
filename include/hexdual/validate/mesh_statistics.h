// MeshStatistics: counts and topological invariants of a hex mesh.
//
// Entity counts; boundary quads (quads on exactly one hex); interior vertices (vertices on no boundary
// quad, so a vertex on no hex at all counts as interior); connected components, where two hexes are
// connected when they share a quad (entities on no hex form no component and are counted apart); the Euler
// characteristic of the volume, V - E + F - H over all live entities; the boundary surface split into
// components (boundary quads connected through shared edges), each with V - E + F of its own vertices,
// edges and quads; the parity of the hex count; the scaled Jacobian summary.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hexdual/geometry/quality_summary.h"
#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

struct BoundaryComponentStatistics {
  std::size_t num_vertices = 0;
  std::size_t num_edges = 0;
  std::size_t num_quads = 0;
  long long euler_characteristic = 0;  ///< V - E + F of this component (2 for a sphere, 0 for a torus)
};

struct MeshStatistics {
  std::size_t num_vertices = 0;
  std::size_t num_edges = 0;
  std::size_t num_quads = 0;
  std::size_t num_hexes = 0;
  std::size_t num_boundary_quads = 0;
  std::size_t num_interior_vertices = 0;
  std::size_t num_components = 0;  ///< components of hexes linked through shared quads
  std::size_t num_vertices_off_hexes = 0;  ///< vertices that are a corner of no hex
  std::size_t num_edges_off_hexes = 0;     ///< edges on no quad of a hex
  std::size_t num_quads_off_hexes = 0;     ///< quads on no hex
  long long euler_characteristic = 0;      ///< V - E + F - H
  std::vector<BoundaryComponentStatistics> boundary_components;  ///< ordered by smallest quad handle
  std::string hex_parity;  ///< "even" or "odd"
  QualitySummary quality;  ///< scaled Jacobian min / mean, inverted and degenerate counts
};

/// Only the entity counts, the volume's Euler characteristic and the parity: safe on any kernel state.
[[nodiscard]] MeshStatistics compute_entity_counts(const HexMesh& mesh);

/// All statistics; the quality summary is left empty unless with_quality. Requires that every live
/// entity refers only to live entities (validate checks that first).
[[nodiscard]] MeshStatistics compute_mesh_statistics(const HexMesh& mesh, bool with_quality = true);

}  // namespace hexdual
