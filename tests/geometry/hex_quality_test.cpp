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

// The six Verdict measures on hexes where each is worked out by hand.

struct Expected {
  double scaled_jacobian, jacobian, edge_ratio, skew, taper, shape;
};

void expect_measures(const Corners& hex, const Expected& e, double tolerance = 1e-14) {
  const double values[] = {e.scaled_jacobian, e.jacobian, e.edge_ratio, e.skew, e.taper, e.shape};
  for (HexMeasure measure : all_hex_measures) {
    const QualityValue q = hex_measure(measure, hex);
    EXPECT_FALSE(q.degenerate) << measure_name(measure);
    EXPECT_NEAR(q.value, values[static_cast<int>(measure)], tolerance) << measure_name(measure);
  }
}

TEST(HexMeasures, UnitCube) { expect_measures(unit_cube_corners(), {1, 1, 1, 0, 0, 1}); }

TEST(HexMeasures, Box2x3x4) {
  // Every corner: det 24, squared edge lengths 4 + 9 + 16 = 29.
  const Eigen::Matrix3d scale = Eigen::Vector3d(2, 3, 4).asDiagonal();
  expect_measures(mapped(unit_cube_corners(), scale, Vec3(-1, 7, 3)),
                  {1, 24, 2, 0, 0, 3.0 * std::cbrt(24.0 * 24.0) / 29.0});
}

TEST(HexMeasures, StretchedBox) {
  // 1 x 1 x 10: the longest edges are the vertical ones (edges 8-11).
  const Eigen::Matrix3d scale = Eigen::Vector3d(1, 1, 10).asDiagonal();
  expect_measures(mapped(unit_cube_corners(), scale, Vec3::Zero()),
                  {1, 10, 10, 0, 0, 3.0 * std::cbrt(100.0) / 102.0}, 1e-13);
}

TEST(HexMeasures, ShearedParallelepiped) {
  // Columns (2,0,0), (1,1,0), (0,0,3): the principal axes are the columns. Skew: the cosine between the
  // first two is 2 / (2 sqrt 2). Edges 2, sqrt 2, 3. An affine image has no taper. Shape: det 6 and squared
  // lengths 4 + 2 + 9 at every corner.
  Eigen::Matrix3d a;
  a << 2, 1, 0, 0, 1, 0, 0, 0, 3;
  expect_measures(mapped(unit_cube_corners(), a, Vec3(1, 1, 1)),
                  {1 / std::sqrt(2.0), 6, 3 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0, 3 * std::cbrt(36.0) / 15});
}

TEST(HexMeasures, TaperedBox) {
  // Unit square at the bottom, the square of side 1/2 centred above it at height 1. Sums over corners:
  // e_x = (3,0,0), e_y = (0,3,0), e_z = (0,0,4) (orthogonal: no skew); t_xy = 0, t_xz = t_yz of length 1,
  // so taper = 1 / min(3, 4). Every corner has scaled Jacobian 1 / |(1/4, 1/4, 1)| = 2 sqrt 2 / 3. Corner
  // Jacobians 1 (bottom) and 1/4 (top), centre 3/4 * 3/4 * 1. Edges 1, 1/2 and sqrt(9/8). Shape at a top
  // corner: 3 (1/4)^(2/3) / (1/4 + 1/4 + 9/8), below the bottom corners' 3 / (1 + 1 + 9/8).
  Corners hex = unit_cube_corners();
  hex[4] = Vec3(0.25, 0.25, 1);
  hex[5] = Vec3(0.75, 0.25, 1);
  hex[6] = Vec3(0.75, 0.75, 1);
  hex[7] = Vec3(0.25, 0.75, 1);
  expect_measures(hex, {2 * std::sqrt(2.0) / 3, 0.25, std::sqrt(9.0 / 8.0) / 0.5, 0, 1.0 / 3.0,
                        3 * std::cbrt(1.0 / 16.0) / 1.625});
  EXPECT_NEAR(centre_jacobian(hex), 9.0 / 16.0, 1e-15);
}

TEST(HexMeasures, MirroredCube) { expect_measures(mapped(unit_cube_corners(), Eigen::Vector3d(-1, 1, 1).asDiagonal(), Vec3::Zero()), {-1, -1, 1, 0, 0, 0}); }

TEST(HexMeasures, CollapsedEdge) {
  // Corner 7 moved onto corner 6. Sums over corners: e_x = (3,0,0), e_y = (1,4,0), e_z = (1,0,4); skew is the
  // cosine between e_x and e_y (or e_z), 1 / sqrt 17. t_xy = (-1,0,0) over min(3, sqrt 17), t_xz of length 1
  // over 3 too, t_yz = (1,0,0) over sqrt 17: taper 1/3. Corners 6 and 7 have Jacobian 0: shape 0.
  Corners hex = unit_cube_corners();
  hex[7] = hex[6];
  EXPECT_TRUE(scaled_jacobian(hex).degenerate);
  EXPECT_TRUE(edge_ratio(hex).degenerate);
  EXPECT_EQ(edge_ratio(hex).value, 0.0);
  EXPECT_FALSE(skew(hex).degenerate);
  EXPECT_NEAR(skew(hex).value, 1 / std::sqrt(17.0), 1e-15);
  EXPECT_FALSE(taper(hex).degenerate);
  EXPECT_NEAR(taper(hex).value, 1.0 / 3.0, 1e-15);
  EXPECT_EQ(shape(hex).value, 0.0);
  EXPECT_FALSE(shape(hex).degenerate);
  EXPECT_EQ(hex_measure(HexMeasure::jacobian, hex).value, 0.0);
}

TEST(HexMeasures, FlatHexIsDegenerateWhereVerdictDividesByZero) {
  // All corners on z = 0: the vertical edges and the principal axis z have zero length.
  Corners hex = unit_cube_corners();
  for (int c = 4; c < 8; ++c) hex[c] = hex[c - 4];
  for (HexMeasure measure : {HexMeasure::scaled_jacobian, HexMeasure::edge_ratio, HexMeasure::skew, HexMeasure::taper})
    EXPECT_TRUE(hex_measure(measure, hex).degenerate) << measure_name(measure);
  EXPECT_EQ(hex_measure(HexMeasure::jacobian, hex).value, 0.0);
  EXPECT_EQ(hex_measure(HexMeasure::shape, hex).value, 0.0);
}

TEST(HexMeasures, DoNotDependOnTheUnitOfLength) {
  // Verdict's absolute thresholds give shape 0 for a cube of side 1e-11 (det 1e-33 < 1e-30); here it is 1.
  const Eigen::Matrix3d tiny = Eigen::Matrix3d::Identity() * 1e-11;
  const Corners hex = mapped(unit_cube_corners(), tiny, Vec3::Zero());
  expect_measures(hex, {1, 1e-33, 1, 0, 0, 1}, 1e-14);
  Corners collapsed = hex;
  collapsed[7] = collapsed[6];
  EXPECT_TRUE(scaled_jacobian(collapsed).degenerate);
}

TEST(HexMeasures, NamesRoundTrip) {
  for (HexMeasure measure : all_hex_measures) EXPECT_EQ(measure_from_name(measure_name(measure)), measure);
  EXPECT_FALSE(measure_from_name("beauty").has_value());
  EXPECT_TRUE(higher_is_better(HexMeasure::shape));
  EXPECT_FALSE(higher_is_better(HexMeasure::skew));
}

TEST(HexJacobian, MinJacobianIncludesTheCentre) {
  // The top face of the unit cube turned by 90 degrees about the vertical axis through its centre: top
  // corners 4, 5, 6, 7 at (1,0,1), (1,1,1), (0,1,1), (0,0,1). Every corner Jacobian is 1 (at corner 0: edge
  // vectors (1,0,0), (0,1,0), (1,0,1)); the principal axes are (1/2,1/2,0), (-1/2,1/2,0), (0,0,1), det 1/2.
  Corners hex = unit_cube_corners();
  hex[4] = Vec3(1, 0, 1);
  hex[5] = Vec3(1, 1, 1);
  hex[6] = Vec3(0, 1, 1);
  hex[7] = Vec3(0, 0, 1);
  for (double j : corner_jacobians(hex)) EXPECT_NEAR(j, 1.0, 1e-15);
  EXPECT_NEAR(centre_jacobian(hex), 0.5, 1e-15);
  EXPECT_NEAR(min_jacobian(hex), 0.5, 1e-15);
  // The scaled Jacobian: 1 at the centre (orthogonal axes), 1 / sqrt 2 at each corner.
  EXPECT_NEAR(scaled_jacobian(hex).value, 1 / std::sqrt(2.0), 1e-15);
}

TEST(Histogram, BinsBoundariesAndOutliers) {
  const std::vector<double> values = {-1.0, -0.95, 0.0, 0.3, 0.99, 1.0, 5.0, -7.0};
  const Histogram h = make_histogram(values, -1.0, 1.0, 20);
  ASSERT_EQ(h.counts.size(), 20u);
  EXPECT_EQ(h.counts[0], 3u);   // -1, -0.95 and the outlier -7
  EXPECT_EQ(h.counts[10], 1u);  // 0 starts bin 10
  EXPECT_EQ(h.counts[13], 1u);  // 0.3 starts bin 13
  EXPECT_EQ(h.counts[19], 3u);  // 0.99, 1 (the last bin includes its end) and the outlier 5
  std::size_t total = 0;
  for (std::size_t c : h.counts) total += c;
  EXPECT_EQ(total, values.size());
}

TEST(Histogram, ZeroWidthRangePutsEverythingInTheFirstBin) {
  const std::vector<double> values = {2.0, 2.0, 2.0};
  const Histogram h = make_histogram(values, 2.0, 2.0, 10);
  EXPECT_EQ(h.counts[0], 3u);
}

TEST(MeasureSummary, LeavesDegenerateHexesOut) {
  // A unit cube, a 2 x 1 x 1 box and a hex with a collapsed edge, as three separate hexes.
  HexMeshSource source;
  Corners box = unit_cube_corners();
  for (Vec3& p : box) p.x() *= 2.0;
  Corners collapsed = unit_cube_corners();
  collapsed[7] = collapsed[6];
  int copy = 0;
  for (const Corners& hex : {unit_cube_corners(), box, collapsed}) {
    for (const Vec3& p : hex) source.points.push_back(p + Vec3(0, 0, 3.0 * copy));
    const auto base = static_cast<std::uint32_t>(8 * copy++);
    source.hexes.push_back({base, base + 1, base + 2, base + 3, base + 4, base + 5, base + 6, base + 7});
  }
  const BuildResult built = build_hex_mesh(source);
  ASSERT_TRUE(built.findings.empty());
  const MeasureSummary ratio = summarize_measure(built.mesh, HexMeasure::edge_ratio);
  EXPECT_EQ(ratio.num_hexes, 3u);
  EXPECT_EQ(ratio.num_measured, 2u);
  EXPECT_EQ(ratio.num_degenerate, 1u);
  EXPECT_EQ(ratio.min, 1.0);
  EXPECT_EQ(ratio.max, 2.0);
  EXPECT_EQ(ratio.mean, 1.5);
  EXPECT_EQ(ratio.histogram.low, 1.0);
  EXPECT_EQ(ratio.histogram.high, 2.0);
  EXPECT_EQ(ratio.histogram.counts.front(), 1u);
  EXPECT_EQ(ratio.histogram.counts.back(), 1u);
  const MeasureSummary jacobian = summarize_measure(built.mesh, HexMeasure::jacobian);
  EXPECT_EQ(jacobian.num_degenerate, 0u);
  EXPECT_EQ(jacobian.min, 0.0);
  EXPECT_EQ(jacobian.max, 2.0);
  const std::vector<QualityValue> values = measure_values(built.mesh, HexMeasure::scaled_jacobian);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_TRUE(values[2].degenerate);
}

}  // namespace
}  // namespace hexdual
