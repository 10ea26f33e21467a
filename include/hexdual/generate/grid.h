// make_grid: a structured block of nx * ny * nz hexes, optionally with its interior vertices jittered.
//
// The grid spans origin .. origin + (nx, ny, nz) * spacing; vertex (i, j, k) sits at
// origin + (i, j, k) * spacing, and hex (i, j, k) has that vertex as its corner 0, corners in VTK order with
// positive orientation. Entities are numbered i fastest, then j, then k. Jitter moves each interior vertex by
// an independent uniform offset in [-jitter, jitter] * spacing per axis, from a std::mt19937_64 seeded with
// `seed`, so a seed always gives the same mesh; boundary vertices stay put.
// Jitter is limited to max_grid_jitter = 1/6, the bound that keeps every corner Jacobian positive for every
// draw: each edge vector then differs from its lattice edge by less than 2 * jitter * spacing per axis, so
// the corner's 3x3 matrix (scaled by 1/spacing per axis) has diagonal > 1 - 2j and off-diagonal column sums
// < 4j, strictly diagonally dominant when j < 1/6. The bound is tight: at j = 1/6 some draws reach det 0
// (the worst case is 1 - 6j), and above it some draws invert a corner, so a bound of 0.5 would not do.
// With label_sides, each boundary quad is labelled by the side of the block it lies on (a boundary condition
// per side): 1 at x = min, 2 at x = max, 3 and 4 for y, 5 and 6 for z.
#pragma once

#include <cstdint>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// The largest jitter (exclusive) for which every jittered hex is guaranteed valid.
inline constexpr double max_grid_jitter = 1.0 / 6.0;

struct GridOptions {
  int nx = 1;
  int ny = 1;
  int nz = 1;
  Vec3 spacing{1.0, 1.0, 1.0};   ///< edge lengths along x, y, z; each must be > 0
  Vec3 origin{0.0, 0.0, 0.0};    ///< position of vertex (0, 0, 0)
  double jitter = 0.0;           ///< fraction of spacing, in [0, max_grid_jitter)
  std::uint64_t seed = 0;        ///< seed of the jitter's std::mt19937_64
  bool label_sides = false;      ///< label the boundary quads 1..6 by side (see above)
};

/// The grid described by `options`. Throws std::invalid_argument, naming the value, when a count is < 1,
/// a spacing is not > 0, a spacing or the origin is not finite, or jitter is outside [0, max_grid_jitter).
[[nodiscard]] HexMesh make_grid(const GridOptions& options);

}  // namespace hexdual
