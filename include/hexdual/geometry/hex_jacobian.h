// Hex Jacobians: the determinants that say whether a trilinear hex is inverted, at its corners and centre.
//
// The Jacobian at corner c is det[n0 - c, n1 - c, n2 - c], with n0, n1, n2 the corner's neighbours along
// the hex's edges in reference_hex::corner_neighbours order; it is positive at every corner of a positively
// oriented hex (the unit cube in VTK order gives 1 at each corner). The centre Jacobian is the determinant
// of the three principal axes, each (sum of the corners of the + face - sum of the corners of the - face)/4,
// as Verdict computes them; it is 1 for the unit cube too. Verdict's hex Jacobian measure is the smallest of
// these 9 values (min_jacobian).
#pragma once

#include <array>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// The three edge vectors leaving corner c, in the right-handed order of reference_hex::corner_neighbours.
[[nodiscard]] std::array<Vec3, 3> corner_edge_vectors(const std::array<Vec3, 8>& corners, int c);

/// The principal axes of the hex (x, y, z in the reference element), each a difference of face sums / 4.
[[nodiscard]] std::array<Vec3, 3> principal_axes(const std::array<Vec3, 8>& corners);

/// The 8 corner Jacobians, indexed by corner.
[[nodiscard]] std::array<double, 8> corner_jacobians(const std::array<Vec3, 8>& corners);

/// The Jacobian at the centre: det of the principal axes.
[[nodiscard]] double centre_jacobian(const std::array<Vec3, 8>& corners);

/// The smallest of the 8 corner Jacobians; a hex with a value <= 0 is inverted (or flat) at that corner.
[[nodiscard]] double min_corner_jacobian(const std::array<Vec3, 8>& corners);

/// The smallest of the 8 corner Jacobians and the centre Jacobian: Verdict's (and VTK's) hex Jacobian.
[[nodiscard]] double min_jacobian(const std::array<Vec3, 8>& corners);

}  // namespace hexdual
