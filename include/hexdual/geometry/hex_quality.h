// Quality measures of one hex, with Verdict's definitions (the ones VTK's vtkMeshQuality uses for
// hexahedra). Corners are in VTK order (reference_hex); "principal axes" are those of hex_jacobian.h.
//
//   scaled_jacobian  at each of the 8 corners, det of the corner's three edge vectors after normalising each
//                    to unit length; at the centre, the same for the principal axes; the minimum of these 9,
//                    clamped to [-1, 1]. 1 for any box, det of the normalised columns for a parallelepiped,
//                    -1 for a mirrored cube.
//   jacobian         the smallest of the 8 corner Jacobians and the centre Jacobian (min_jacobian); 1 for the
//                    unit cube, it scales with the volume.
//   edge_ratio       longest edge / shortest edge, over the 12 edges; 1 for a cube.
//   skew             the largest |cos| of the angles between the principal axes; 0 for a box.
//   taper            the largest, over the three pairs (i, j) of principal directions, of |t_ij| / min(|e_i|,
//                    |e_j|), where e_i = sum over corners of s_i(c) x_c and t_ij = sum of s_i(c) s_j(c) x_c
//                    (s = -1 or +1, the corner's side in reference direction i); 0 for a parallelepiped.
//   shape            the smallest, over the 8 corners, of 3 det(A)^(2/3) / |A|_F^2 with A the corner's edge
//                    vectors; 1 for a cube, 0 as soon as one corner Jacobian is <= 0.
//
// Where Verdict divides by a length that is zero it returns a huge number (VTK: 1e30), which reads as
// "perfect" in a minimum of scaled Jacobians. Here such a value is reported as degenerate instead: `degenerate`
// is set and `value` is 0. That happens for scaled_jacobian when one of its 27 vectors has (nearly) zero
// length, for edge_ratio when the shortest edge does, for skew and taper when a principal axis does. jacobian
// and shape are always defined. "Nearly zero" is relative to the hex's size: a length below
// degenerate_length_ratio times the diagonal of the hex's bounding box (or any length when the box has no
// extent), so the measures do not depend on the unit of length; Verdict's thresholds are absolute (1e-30).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

inline constexpr double degenerate_length_ratio = 1e-12;

/// A measure's value for one hex; `value` is meaningful only when not degenerate (it is 0 then).
struct QualityValue {
  double value = 0.0;
  bool degenerate = false;  ///< undefined for this hex: a length it divides by is (nearly) zero
};

/// The scaled Jacobian's value: in [-1, 1], 0 when degenerate.
using ScaledJacobian = QualityValue;

enum class HexMeasure { scaled_jacobian, jacobian, edge_ratio, skew, taper, shape };

inline constexpr int num_hex_measures = 6;
inline constexpr std::array<HexMeasure, num_hex_measures> all_hex_measures{
    HexMeasure::scaled_jacobian, HexMeasure::jacobian, HexMeasure::edge_ratio,
    HexMeasure::skew,            HexMeasure::taper,    HexMeasure::shape};

/// "scaled_jacobian", "jacobian", "edge_ratio", "skew", "taper", "shape".
[[nodiscard]] std::string_view measure_name(HexMeasure measure);
/// The measure of that name, or nothing.
[[nodiscard]] std::optional<HexMeasure> measure_from_name(std::string_view name);
/// Whether a larger value means a better hex (scaled_jacobian, jacobian, shape) or a worse one.
[[nodiscard]] bool higher_is_better(HexMeasure measure);

[[nodiscard]] ScaledJacobian scaled_jacobian(const std::array<Vec3, 8>& corners);
[[nodiscard]] QualityValue edge_ratio(const std::array<Vec3, 8>& corners);
[[nodiscard]] QualityValue skew(const std::array<Vec3, 8>& corners);
[[nodiscard]] QualityValue taper(const std::array<Vec3, 8>& corners);
[[nodiscard]] QualityValue shape(const std::array<Vec3, 8>& corners);

/// Any of the six measures (jacobian is min_jacobian of hex_jacobian.h, never degenerate).
[[nodiscard]] QualityValue hex_measure(HexMeasure measure, const std::array<Vec3, 8>& corners);

}  // namespace hexdual
