// face_shrink_obstacle: whether a face shrink at an interior quad F leaves a mesh that no geometry can make
// valid, whatever smoothing does (docs/smoothing.md, "What the targets gave"). Two configurations do:
// - an interior edge of F with 3 hexes: FS takes one hex from each edge of F, so 2 are left; they share both faces at
//   the edge, and at each end of it their corner frames hold the same three vectors in opposite orders, so
//   their determinants have opposite signs;
// - a doubled corner: at a corner u of F, a quad already spans the edges from u to H's and K's corners beyond
//   F (the cap of an earlier FS there); FS's cap would be a second quad on that corner, and the corner
//   tetrahedra at u can then be positive only with the hexes at u covering its neighbourhood twice.
// The topology is still legal (FS's preconditions do not forbid either); the CLI warns before such a shrink.
#pragma once

#include <string>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

struct FaceShrinkObstacle {
  enum class Kind { none, valence_three_edge, doubled_corner };
  Kind kind = Kind::none;
  EdgeHandle edge;      ///< valence_three_edge: the edge of F with 3 hexes
  VertexHandle corner;  ///< doubled_corner: the corner of F
  explicit operator bool() const { return kind != Kind::none; }
};

/// The first obstacle found at F (edges before corners), or Kind::none. A quad that is not live and
/// interior, or whose two hexes are not distinct, has none here: face_shrink's preconditions refuse it.
[[nodiscard]] FaceShrinkObstacle face_shrink_obstacle(const HexMesh& mesh, QuadHandle f);

/// One sentence on the obstacle, naming its entity, e.g. "edge 12 of the quad has 3 hexes: ...".
[[nodiscard]] std::string describe(const FaceShrinkObstacle& obstacle);

}  // namespace hexdual
