// BoundaryCurves: curves through the boundary edges of a hex mesh, a smooth guess at the surface its
// boundary quads approximate (no CAD model), so that an edit cutting boundary edges can put the new
// vertices on that surface rather than on the straight edges (refine_uniformly with curved_boundary).
//
// A boundary edge (one with a boundary quad) is smooth when it has exactly two boundary quads and their
// outward normals are within the feature angle of each other, else a crease. A smooth edge becomes the
// cubic of PN triangles (Vlachos et al. 2001): its tangent at each end is the chord projected onto the
// tangent plane of the surface there, whose normal is the sum of the area-weighted normals of the boundary
// quads around that end that the edge's quads reach without crossing a crease (so a flat face next to a
// rim stays flat). A crease becomes a Catmull-Rom cubic along the crease: its tangent at an end where
// exactly one other crease continues is along the line from that crease's far end to this edge's far end
// (a circle sampled evenly is followed to O(h^4)); at a corner (one crease, or three or more) it is the
// chord. An edge not on the boundary stays straight.
#pragma once

#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

class BoundaryCurves {
 public:
  /// Reads the boundary of `mesh` (which must outlive this object and not change while it is used).
  BoundaryCurves(const HexMesh& mesh, double feature_angle_degrees);

  /// The point at fraction s (0 at the edge's first vertex, 1 at its second) along the curve of edge e.
  [[nodiscard]] Vec3 point(EdgeHandle e, double s) const;

 private:
  [[nodiscard]] Vec3 outward_normal(QuadHandle q) const;  // area-weighted
  [[nodiscard]] bool is_crease(EdgeHandle e) const;
  [[nodiscard]] Vec3 tangent(EdgeHandle e, int end) const;  // at vertex `end`, pointing into the edge
  [[nodiscard]] Vec3 surface_normal(EdgeHandle e, VertexHandle at) const;

  const HexMesh& mesh_;
  double cos_feature_;
  std::vector<char> on_boundary_;  // by edge
  std::vector<char> crease_;       // by edge
};

}  // namespace hexdual
