// Scaled Jacobian of a hex, with Verdict's definition (hex_scaled_jacobian).
//
// At each of the 8 corners, the determinant of the corner's three edge vectors after normalising each to
// unit length; at the centre, the same for the three principal axes. The scaled Jacobian is the minimum of
// these 9 values, clamped to [-1, 1]: 1 for any box, det of the normalised columns for a parallelepiped, -1
// for a mirrored cube. When one of those 27 vectors is (nearly) of zero length the value is undefined and
// the hex is reported degenerate instead of being given a value: Verdict returns a huge number there, which
// reads as "perfect" in a minimum; here `degenerate` is set and `value` is 0.
//
// "Nearly zero" is relative to the hex's size: a length below degenerate_length_ratio times the diagonal of
// the hex's bounding box (or any length when the box has no extent).
#pragma once

#include <array>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

inline constexpr double degenerate_length_ratio = 1e-12;

struct ScaledJacobian {
  double value = 0.0;       ///< in [-1, 1]; 0 when degenerate
  bool degenerate = false;  ///< some edge vector or principal axis has (nearly) zero length
};

[[nodiscard]] ScaledJacobian scaled_jacobian(const std::array<Vec3, 8>& corners);

}  // namespace hexdual
