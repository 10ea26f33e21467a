#include "hexdual/geometry/hex_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <optional>

#include "hexdual/geometry/hex_jacobian.h"

namespace hexdual {

namespace {

double bounding_box_diagonal(const std::array<Vec3, 8>& corners) {
  Vec3 low = corners[0];
  Vec3 high = corners[0];
  for (const Vec3& p : corners) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return (high - low).norm();
}

/// det of the three vectors after normalising each, or nothing when one is shorter than min_length.
std::optional<double> normalised_determinant(const std::array<Vec3, 3>& vectors, double min_length) {
  std::array<Vec3, 3> unit;
  for (int i = 0; i < 3; ++i) {
    const double length = vectors[i].norm();
    if (!(length > min_length)) return std::nullopt;
    unit[i] = vectors[i] / length;
  }
  return unit[0].dot(unit[1].cross(unit[2]));
}

}  // namespace

ScaledJacobian scaled_jacobian(const std::array<Vec3, 8>& corners) {
  const double min_length = degenerate_length_ratio * bounding_box_diagonal(corners);
  std::optional<double> smallest = normalised_determinant(principal_axes(corners), min_length);
  for (int c = 0; c < 8 && smallest; ++c) {
    const std::optional<double> at_corner = normalised_determinant(corner_edge_vectors(corners, c), min_length);
    smallest = at_corner ? std::optional<double>(std::min(*smallest, *at_corner)) : std::nullopt;
  }
  if (!smallest) return {.value = 0.0, .degenerate = true};
  return {.value = std::clamp(*smallest, -1.0, 1.0), .degenerate = false};
}

}  // namespace hexdual
