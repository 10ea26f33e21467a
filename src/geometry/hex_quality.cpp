#include "hexdual/geometry/hex_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

using Corners = std::array<Vec3, 8>;

constexpr QualityValue degenerate_value{.value = 0.0, .degenerate = true};

double bounding_box_diagonal(const Corners& corners) {
  Vec3 low = corners[0];
  Vec3 high = corners[0];
  for (const Vec3& p : corners) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return (high - low).norm();
}

/// Lengths at or below this are "nearly zero" for this hex (see the header).
double degenerate_length(const Corners& corners) { return degenerate_length_ratio * bounding_box_diagonal(corners); }

/// det of the three vectors after normalising each, or nothing when one is not longer than min_length.
std::optional<double> normalised_determinant(const std::array<Vec3, 3>& vectors, double min_length) {
  std::array<Vec3, 3> unit;
  for (int i = 0; i < 3; ++i) {
    const double length = vectors[i].norm();
    if (!(length > min_length)) return std::nullopt;
    unit[i] = vectors[i] / length;
  }
  return unit[0].dot(unit[1].cross(unit[2]));
}

/// The side (-1 or +1) of corner c in reference direction `axis` (x, y, z).
constexpr double side(int c, int axis) {
  // Reference coordinates of the VTK corners: x is 1 for corners 1, 2, 5, 6; y for 2, 3, 6, 7; z for 4..7.
  constexpr std::array<std::array<int, 3>, 8> unit_cube{
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  return unit_cube[c][axis] == 1 ? 1.0 : -1.0;
}

/// Verdict's e_i: sum over corners of s_i(c) x_c (four times the principal axis i).
Vec3 axis_sum(const Corners& corners, int i) {
  Vec3 sum = Vec3::Zero();
  for (int c = 0; c < 8; ++c) sum += side(c, i) * corners[c];
  return sum;
}

/// Verdict's t_ij: sum over corners of s_i(c) s_j(c) x_c, the bilinear (taper) term of the trilinear map.
Vec3 cross_term_sum(const Corners& corners, int i, int j) {
  Vec3 sum = Vec3::Zero();
  for (int c = 0; c < 8; ++c) sum += side(c, i) * side(c, j) * corners[c];
  return sum;
}

}  // namespace

std::string_view measure_name(HexMeasure measure) {
  switch (measure) {
    case HexMeasure::scaled_jacobian: return "scaled_jacobian";
    case HexMeasure::jacobian: return "jacobian";
    case HexMeasure::edge_ratio: return "edge_ratio";
    case HexMeasure::skew: return "skew";
    case HexMeasure::taper: return "taper";
    case HexMeasure::shape: return "shape";
  }
  return "unknown";
}

std::optional<HexMeasure> measure_from_name(std::string_view name) {
  for (HexMeasure measure : all_hex_measures)
    if (measure_name(measure) == name) return measure;
  return std::nullopt;
}

bool higher_is_better(HexMeasure measure) {
  return measure == HexMeasure::scaled_jacobian || measure == HexMeasure::jacobian || measure == HexMeasure::shape;
}

ScaledJacobian scaled_jacobian(const Corners& corners) {
  const double min_length = degenerate_length(corners);
  std::optional<double> smallest = normalised_determinant(principal_axes(corners), min_length);
  for (int c = 0; c < 8 && smallest; ++c) {
    const std::optional<double> at_corner = normalised_determinant(corner_edge_vectors(corners, c), min_length);
    smallest = at_corner ? std::optional<double>(std::min(*smallest, *at_corner)) : std::nullopt;
  }
  if (!smallest) return degenerate_value;
  return {.value = std::clamp(*smallest, -1.0, 1.0), .degenerate = false};
}

QualityValue edge_ratio(const Corners& corners) {
  double shortest = std::numeric_limits<double>::infinity();
  double longest = 0.0;
  for (const auto& edge : reference_hex::edge_corners) {
    const double length = (corners[edge[1]] - corners[edge[0]]).norm();
    shortest = std::min(shortest, length);
    longest = std::max(longest, length);
  }
  if (!(shortest > degenerate_length(corners))) return degenerate_value;
  return {.value = longest / shortest, .degenerate = false};
}

QualityValue skew(const Corners& corners) {
  const double min_length = degenerate_length(corners);
  std::array<Vec3, 3> unit;
  for (int i = 0; i < 3; ++i) {
    const Vec3 axis = axis_sum(corners, i);
    // axis_sum is four times the principal axis: compare the axis itself with the threshold.
    if (!(axis.norm() / 4.0 > min_length)) return degenerate_value;
    unit[i] = axis.normalized();
  }
  const double largest = std::max({std::abs(unit[0].dot(unit[1])), std::abs(unit[0].dot(unit[2])),
                                   std::abs(unit[1].dot(unit[2]))});
  return {.value = largest, .degenerate = false};
}

QualityValue taper(const Corners& corners) {
  const double min_length = degenerate_length(corners);
  std::array<double, 3> axis_length;
  for (int i = 0; i < 3; ++i) {
    axis_length[i] = axis_sum(corners, i).norm();
    if (!(axis_length[i] / 4.0 > min_length)) return degenerate_value;
  }
  double largest = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      largest = std::max(largest, cross_term_sum(corners, i, j).norm() / std::min(axis_length[i], axis_length[j]));
  return {.value = largest, .degenerate = false};
}

QualityValue shape(const Corners& corners) {
  double smallest = 1.0;
  for (int c = 0; c < 8; ++c) {
    const std::array<Vec3, 3> a = corner_edge_vectors(corners, c);
    const double det = a[0].dot(a[1].cross(a[2]));
    if (!(det > 0.0)) return {.value = 0.0, .degenerate = false};
    const double frobenius_squared = a[0].squaredNorm() + a[1].squaredNorm() + a[2].squaredNorm();
    smallest = std::min(smallest, 3.0 * std::cbrt(det * det) / frobenius_squared);
  }
  return {.value = smallest, .degenerate = false};
}

QualityValue hex_measure(HexMeasure measure, const Corners& corners) {
  switch (measure) {
    case HexMeasure::scaled_jacobian: return scaled_jacobian(corners);
    case HexMeasure::jacobian: return {.value = min_jacobian(corners), .degenerate = false};
    case HexMeasure::edge_ratio: return edge_ratio(corners);
    case HexMeasure::skew: return skew(corners);
    case HexMeasure::taper: return taper(corners);
    case HexMeasure::shape: return shape(corners);
  }
  return degenerate_value;
}

}  // namespace hexdual
