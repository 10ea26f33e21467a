// Boundary labels: the labels canonical_form needs to compare states "with the boundary fixed".
//
// Every state a search visits keeps the boundary of the mesh it started from: the dual operations never
// move, merge or split a boundary vertex (open-collapse may give a surviving vertex a boundary vertex's
// position and role under another handle). So a boundary vertex is named by its position: label i + 1 for
// the reference mesh's i-th boundary vertex (by handle), given to whichever vertex of a state sits there.
// Two meshes with the same boundary (mesh/mesh_isomorphism.h pair_boundary_vertices) get the same labels.
#pragma once

#include <cstdint>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

class BoundaryLabelling {
 public:
  /// Labels the boundary vertices (those on a quad with one hex) of `reference` 1, 2, ... by handle order.
  explicit BoundaryLabelling(const HexMesh& reference, double tolerance = 1e-9);

  /// Per vertex handle index of `mesh`: the label of the reference boundary vertex at its position for
  /// each of mesh's boundary vertices, 0 for the others. Throws std::invalid_argument when a boundary vertex
  /// of `mesh` has no reference boundary vertex at its position, or two share one, or some reference
  /// boundary vertex is missed (the boundary is not the reference's).
  [[nodiscard]] std::vector<std::uint32_t> labels(const HexMesh& mesh) const;

  [[nodiscard]] std::size_t size() const { return positions_.size(); }

 private:
  [[nodiscard]] std::uint32_t label_at(const Vec3& p) const;
  std::vector<std::pair<Vec3, std::uint32_t>> positions_;  // sorted by x
  double tolerance_;
};

/// The vertices of `topology` on a quad with exactly one hex, as a flag per vertex handle index.
[[nodiscard]] std::vector<std::uint8_t> boundary_vertex_flags(const HexTopology& topology);

}  // namespace hexdual
