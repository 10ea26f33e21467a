// Tests of the hex Jacobians and the scaled Jacobian against values worked out by hand.
#include "hexdual/geometry/hex_quality.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual {
namespace {

using Corners = std::array<Vec3, 8>;

Corners unit_cube_corners() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
          Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}

Corners mapped(const Corners& corners, const Eigen::Matrix3d& a, const Vec3& shift) {
  Corners result;
  for (int i = 0; i < 8; ++i) result[i] = a * corners[i] + shift;
  return result;
}

TEST(HexJacobian, UnitCubeHasJacobianOneEverywhere) {
  const Corners cube = unit_cube_corners();
  for (double j : corner_jacobians(cube)) EXPECT_EQ(j, 1.0);
  EXPECT_EQ(centre_jacobian(cube), 1.0);
  EXPECT_EQ(min_corner_jacobian(cube), 1.0);
}

TEST(HexQuality, UnitCubeIsExactlyOne) {
  const ScaledJacobian q = scaled_jacobian(unit_cube_corners());
  EXPECT_FALSE(q.degenerate);
  EXPECT_EQ(q.value, 1.0);
}

TEST(HexQuality, BoxIsOne) {
  const Eigen::Matrix3d scale = Eigen::Vector3d(2, 3, 4).asDiagonal();
  const ScaledJacobian q = scaled_jacobian(mapped(unit_cube_corners(), scale, Vec3(5, -1, 2)));
  EXPECT_FALSE(q.degenerate);
  EXPECT_DOUBLE_EQ(q.value, 1.0);
}

TEST(HexQuality, ShearedParallelepipedByHand) {
  // Columns (2,0,0), (1,1,0), (0,0,3): det 6, lengths 2, sqrt 2, 3, so 6 / (6 sqrt 2) = 1/sqrt 2.
  Eigen::Matrix3d a;
  a << 2, 1, 0, 0, 1, 0, 0, 0, 3;
  const Corners hex = mapped(unit_cube_corners(), a, Vec3::Zero());
  const ScaledJacobian q = scaled_jacobian(hex);
  EXPECT_FALSE(q.degenerate);
  EXPECT_NEAR(q.value, 1.0 / std::sqrt(2.0), 1e-14);
  // Every corner Jacobian of an affine image is det(a) = 6.
  for (double j : corner_jacobians(hex)) EXPECT_NEAR(j, 6.0, 1e-12);
  EXPECT_NEAR(centre_jacobian(hex), 6.0, 1e-12);
}

TEST(HexQuality, OneCornerPulledOutByHand) {
  // Corner 6 moved from (1,1,1) to (2,2,2). At corner 6 the edge vectors to 5, 7, 2 are (-1,-2,-1),
  // (-2,-1,-1), (-1,-1,-2): det 4, each of length sqrt 6, so 4 / 6^1.5 = 2 / (3 sqrt 6). The other corners
  // give 1 or 2/sqrt 6, the centre 112 / 27^1.5; the minimum is corner 6's.
  Corners hex = unit_cube_corners();
  hex[6] = Vec3(2, 2, 2);
  const ScaledJacobian q = scaled_jacobian(hex);
  EXPECT_FALSE(q.degenerate);
  EXPECT_NEAR(q.value, 2.0 / (3.0 * std::sqrt(6.0)), 1e-14);
  EXPECT_NEAR(corner_jacobians(hex)[6], 4.0, 1e-14);
  EXPECT_NEAR(corner_jacobians(hex)[5], 2.0, 1e-14);
  EXPECT_NEAR(centre_jacobian(hex), 112.0 / 64.0, 1e-14);  // det of axes (5,1,1)/4, (1,5,1)/4, (1,1,5)/4
}

TEST(HexQuality, MirroredCubeIsMinusOne) {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Corners hex = mapped(unit_cube_corners(), mirror, Vec3::Zero());
  const ScaledJacobian q = scaled_jacobian(hex);
  EXPECT_FALSE(q.degenerate);
  EXPECT_EQ(q.value, -1.0);
  EXPECT_EQ(min_corner_jacobian(hex), -1.0);
}

TEST(HexQuality, CoincidentCornersAreDegenerate) {
  Corners hex = unit_cube_corners();
  hex[7] = hex[6];
  const ScaledJacobian q = scaled_jacobian(hex);
  EXPECT_TRUE(q.degenerate);
  EXPECT_EQ(q.value, 0.0);
  EXPECT_EQ(corner_jacobians(hex)[6], 0.0);
}

TEST(HexQuality, AllCornersCoincidentAreDegenerate) {
  Corners hex;
  hex.fill(Vec3(1, 2, 3));
  EXPECT_TRUE(scaled_jacobian(hex).degenerate);
}

TEST(HexQuality, RandomAffineMapsMatchNormalisedColumnDeterminant) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> entry(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = entry(random);
    const Vec3 shift(entry(random), entry(random), entry(random));
    // Independent formula: det(a) / (|a0| |a1| |a2|).
    const double expected = a.determinant() / (a.col(0).norm() * a.col(1).norm() * a.col(2).norm());
    const Corners hex = mapped(unit_cube_corners(), a, shift);
    const ScaledJacobian q = scaled_jacobian(hex);
    ASSERT_FALSE(q.degenerate);
    EXPECT_NEAR(q.value, expected, 1e-9) << "trial " << trial;
    EXPECT_NEAR(min_corner_jacobian(hex), a.determinant(), 1e-9) << "trial " << trial;
    EXPECT_NEAR(centre_jacobian(hex), a.determinant(), 1e-9) << "trial " << trial;
  }
}

TEST(QualitySummary, CountsInvertedAndDegenerateHexes) {
  // Three separate hexes: a unit cube, a mirrored cube (its corners in swapped top/bottom order) and one
  // with two coincident corner positions.
  HexMeshSource source;
  const Corners cube = unit_cube_corners();
  for (int copy = 0; copy < 3; ++copy)
    for (const Vec3& p : cube) source.points.push_back(p + Vec3(3.0 * copy, 0, 0));
  source.points[16 + 7] = source.points[16 + 6];
  source.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {12, 13, 14, 15, 8, 9, 10, 11}, {16, 17, 18, 19, 20, 21, 22, 23}};
  const BuildResult built = build_hex_mesh(source);
  ASSERT_TRUE(built.findings.empty());
  const QualitySummary summary = summarize_scaled_jacobian(built.mesh);
  EXPECT_EQ(summary.num_hexes, 3u);
  EXPECT_EQ(summary.num_measured, 2u);
  EXPECT_EQ(summary.num_inverted, 1u);
  EXPECT_EQ(summary.num_degenerate, 1u);
  EXPECT_EQ(summary.min_scaled_jacobian, -1.0);
  EXPECT_EQ(summary.mean_scaled_jacobian, 0.0);
}

}  // namespace
}  // namespace hexdual
