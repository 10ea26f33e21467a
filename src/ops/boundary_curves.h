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
// exactly one other crease continues, turning by no more than the feature angle, is along the line from
// that crease's far end to this edge's far end (a circle sampled evenly is followed to O(h^4)); at a corner
// (one crease, three or more, or two meeting at a sharper turn) it is the chord. An edge not on the
// boundary stays straight. The normals are summed once per vertex and side of the creases, so building
// costs O(boundary) and each curve O(1) beyond its ends' valences.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// Throws OperationError (feature-angle-in-range, for `operation`) unless 0 < degrees < 180.
void check_feature_angle(const char* operation, double degrees);

class BoundaryCurves {
 public:
  /// A cubic Bezier curve from the edge's first vertex (s = 0) to its second (s = 1).
  struct Cubic {
    std::array<Vec3, 4> control;
    [[nodiscard]] Vec3 at(double s) const {
      const double r = 1.0 - s;
      return r * r * r * control[0] + 3.0 * r * r * s * control[1] + 3.0 * r * s * s * control[2] + s * s * s * control[3];
    }
  };

  /// Reads the boundary of `mesh` (which must outlive this object and not change while it is used).
  BoundaryCurves(const HexMesh& mesh, double feature_angle_degrees);

  /// The curve of boundary edge e; none for an edge not on the boundary (it stays straight).
  [[nodiscard]] std::optional<Cubic> cubic(EdgeHandle e) const;

 private:
  [[nodiscard]] Vec3 outward_normal(QuadHandle q) const;  // area-weighted
  [[nodiscard]] bool is_crease(EdgeHandle e) const { return crease_[e.index()] != 0; }
  [[nodiscard]] Vec3 tangent(EdgeHandle e, int end) const;  // at vertex `end`, pointing into the edge
  void sum_normals_at(VertexHandle v);

  const HexMesh& mesh_;
  double cos_feature_;
  std::vector<char> on_boundary_;  // by edge
  std::vector<char> crease_;       // by edge
  // By (boundary quad, its vertex): the normal summed over the quads around the vertex on the quad's side
  // of the creases there.
  std::unordered_map<std::uint64_t, Vec3> side_normal_;
};

}  // namespace hexdual
