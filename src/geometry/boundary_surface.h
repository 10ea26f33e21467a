// BoundarySurface: the boundary as it was before smoothing, near each sliding vertex (private to smooth).
//
// Sliding vertices move in the tangent plane (or along the crease line) of the boundary quads around them,
// which leaves a curved surface by about d^2 / (2R) for a move d on a radius R. After smoothing, each is put
// back on the surface it came from: a smooth spot (2 directions) onto the nearest point of the original
// boundary quads within two rings of it that face its way (normals within 60 degrees of its own; each quad
// as the 4 triangles from its centroid), a crease vertex (1 direction) onto the nearest point of its own
// original crease: the crease edges (along its direction, within 30 degrees, their two boundary quads'
// normals more than 20 degrees apart) joined to it by a path of at most 3 of them. A vertex on a straight
// labelled outline has no crease edges and stays where it slid (it slid on a straight line, so it is on
// the surface).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hexdual/geometry/region.h"

namespace hexdual::smoothing_detail {

class BoundarySurface {
 public:
  /// The original surface near each of region.sliding_vertices, at the mesh's current positions.
  BoundarySurface(const HexMesh& mesh, const SmoothingRegion& region);

  /// The point of sliding vertex i's original surface nearest to p (p itself when it has none).
  [[nodiscard]] Vec3 project(std::size_t i, const Vec3& p) const;

 private:
  struct Patch {
    std::vector<std::array<Vec3, 3>> triangles;
    std::vector<std::array<Vec3, 2>> segments;
  };
  std::vector<Patch> patches_;
};

}  // namespace hexdual::smoothing_detail
