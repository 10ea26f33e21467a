#include "hexdual/geometry/hex_jacobian.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

double determinant(const std::array<Vec3, 3>& columns) { return columns[0].dot(columns[1].cross(columns[2])); }

Vec3 face_sum(const std::array<Vec3, 8>& corners, int face) {
  Vec3 sum = Vec3::Zero();
  for (int c : reference_hex::face_corners[face]) sum += corners[c];
  return sum;
}

}  // namespace

std::array<Vec3, 3> corner_edge_vectors(const std::array<Vec3, 8>& corners, int c) {
  const auto& n = reference_hex::corner_neighbours[c];
  return {corners[n[0]] - corners[c], corners[n[1]] - corners[c], corners[n[2]] - corners[c]};
}

std::array<Vec3, 3> principal_axes(const std::array<Vec3, 8>& corners) {
  // Face 2k is the - face and face 2k+1 the + face of reference axis k (x-, x+, y-, y+, z-, z+).
  std::array<Vec3, 3> axes;
  for (int k = 0; k < 3; ++k) axes[k] = (face_sum(corners, 2 * k + 1) - face_sum(corners, 2 * k)) / 4.0;
  return axes;
}

std::array<double, 8> corner_jacobians(const std::array<Vec3, 8>& corners) {
  std::array<double, 8> result;
  for (int c = 0; c < 8; ++c) result[c] = determinant(corner_edge_vectors(corners, c));
  return result;
}

double centre_jacobian(const std::array<Vec3, 8>& corners) { return determinant(principal_axes(corners)); }

double min_corner_jacobian(const std::array<Vec3, 8>& corners) {
  const auto jacobians = corner_jacobians(corners);
  return *std::min_element(jacobians.begin(), jacobians.end());
}

double min_jacobian(const std::array<Vec3, 8>& corners) {
  return std::min(min_corner_jacobian(corners), centre_jacobian(corners));
}

}  // namespace hexdual
