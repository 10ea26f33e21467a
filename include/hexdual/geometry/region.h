// SmoothingRegion: the hexes a local smoother may reshape, and which of their vertices may move and how.
//
// A region starts from seed hexes (what an operation created or modified, see region_of_change) and grows
// by k rings: ring i+1 adds every hex that shares a vertex with ring i. Its vertices are sorted into
//   - free: interior vertices all of whose hexes are in the region; they move in 3D;
//   - sliding: boundary vertices (on a quad with one hex) all of whose hexes are in the region, when
//     sliding is asked for and the boundary is smooth or creased there (see below); they move in the
//     tangent plane, or along the crease line, of the original boundary quads around them;
//   - fixed: the rest: the outer rim (a vertex of a hex outside the region), boundary vertices by default,
//     boundary corners, and vertices of hexes whose corners are not 8 distinct vertices.
//
// Sliding: the unit normals of the boundary quads around a vertex are grouped, each joining the first group
// whose first normal is within feature_angle_degrees of it. One group: a smooth spot, the vertex moves in
// the plane through it normal to the groups' mean normal (2 degrees of freedom). Two groups: a crease, it
// moves along the line through it in the direction n1 x n2 (1 degree of freedom). Three or more: a corner,
// fixed. Moving in a tangent plane keeps a planar boundary exactly; on a curved one the vertex leaves the
// surface by about d^2 / (2R) for a move d on a surface of radius R, and smooth_region puts it back.
//
// Quad labels (boundary conditions) are kept too: a vertex on the outline between boundary quads of
// different labels slides only along that outline, where the outline is straight there (to rounding) and
// its line lies in the directions above; anywhere else (a junction, any bend, a curved outline) it is
// fixed. So sliding never moves a labelled region's outline, and the labels of the boundary quads keep
// meaning the same surface.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

struct RegionOptions {
  int rings = 2;                       ///< how many vertex rings to grow the seeds by (>= 0)
  bool slide_boundary = false;         ///< let boundary vertices move on the boundary surface
  double feature_angle_degrees = 30.0; ///< normals further apart than this belong to different faces
};

/// A boundary vertex that may slide, and the directions it may move in (1 or 2 orthonormal vectors).
struct SlidingVertex {
  VertexHandle vertex;
  std::vector<Vec3> directions;
};

struct SmoothingRegion {
  std::vector<HexHandle> hexes;               ///< sorted by handle, no repeats
  std::vector<VertexHandle> free_vertices;    ///< sorted by handle
  std::vector<SlidingVertex> sliding_vertices;///< sorted by vertex handle
  [[nodiscard]] std::size_t num_movable() const { return free_vertices.size() + sliding_vertices.size(); }
};

/// The seeds and every hex within `rings` vertex rings of them; seeds that are not live are ignored.
/// Sorted by handle.
[[nodiscard]] std::vector<HexHandle> grow_by_rings(const HexTopology& topology, std::span<const HexHandle> seeds,
                                                   int rings);

/// The live hexes an edit created or modified: the seeds of a region around what changed.
[[nodiscard]] std::vector<HexHandle> touched_hexes(const HexTopology& topology, const TopologyChange& change);

/// The region grown from `seeds` by options.rings, with its vertices classified as above.
/// Throws std::invalid_argument when rings < 0 or the feature angle is not in (0, 180).
[[nodiscard]] SmoothingRegion make_region(const HexMesh& mesh, std::span<const HexHandle> seeds,
                                          const RegionOptions& options = {});

/// make_region around what `change` created or modified.
[[nodiscard]] SmoothingRegion region_of_change(const HexMesh& mesh, const TopologyChange& change,
                                               const RegionOptions& options = {});

/// Every live hex; only the boundary (and what sliding leaves fixed) stays put.
[[nodiscard]] SmoothingRegion whole_mesh_region(const HexMesh& mesh, const RegionOptions& options = {});

}  // namespace hexdual
