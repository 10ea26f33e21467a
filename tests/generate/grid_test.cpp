#include "hexdual/generate/grid.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {
namespace {

double min_corner_jacobian(const HexMesh& mesh, HexHandle h) {
  const auto corners = mesh.hex_corners(h);
  double least = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    Eigen::Matrix3d frame;
    for (int i = 0; i < 3; ++i) frame.col(i) = corners[reference_hex::corner_neighbours[c][i]] - corners[c];
    least = std::min(least, frame.determinant());
  }
  return least;
}

struct Size {
  int nx, ny, nz;
};

class GridCounts : public ::testing::TestWithParam<Size> {};

TEST_P(GridCounts, MatchClosedForms) {
  const auto [nx, ny, nz] = GetParam();
  const HexMesh mesh = make_grid({.nx = nx, .ny = ny, .nz = nz});
  const HexTopology& t = mesh.topology();
  const std::size_t X = nx, Y = ny, Z = nz;
  EXPECT_EQ(t.num_vertices(), (X + 1) * (Y + 1) * (Z + 1));
  EXPECT_EQ(t.num_edges(), X * (Y + 1) * (Z + 1) + (X + 1) * Y * (Z + 1) + (X + 1) * (Y + 1) * Z);
  EXPECT_EQ(t.num_quads(), (X + 1) * Y * Z + X * (Y + 1) * Z + X * Y * (Z + 1));
  EXPECT_EQ(t.num_hexes(), X * Y * Z);
  EXPECT_EQ(t.boundary_quads().size(), 2 * (X * Y + Y * Z + Z * X));
}

TEST_P(GridCounts, EveryHexFaceIsItsQuadAndEveryEdgeHasTheRightValence) {
  const auto [nx, ny, nz] = GetParam();
  const HexMesh mesh = make_grid({.nx = nx, .ny = ny, .nz = nz});
  const HexTopology& t = mesh.topology();
  for (HexHandle h : t.hexes())
    for (int f = 0; f < 6; ++f)
      EXPECT_TRUE(same_cycle(t.quad_vertices(t.hex_quads(h)[f]), hex_face_vertices(t, h, f)));
  std::set<std::array<std::uint32_t, 2>> seen;
  for (EdgeHandle e : t.edges()) {
    auto [a, b] = t.edge_vertices(e);
    EXPECT_TRUE(seen.insert({std::min(a.index(), b.index()), std::max(a.index(), b.index())}).second);
    EXPECT_GE(t.edge_valence(e), 2u);
    EXPECT_LE(t.edge_valence(e), 4u);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, GridCounts,
                         ::testing::Values(Size{1, 1, 1}, Size{3, 1, 2}, Size{2, 3, 4}, Size{1, 5, 1}, Size{4, 4, 4}),
                         [](const auto& info) {
                           return std::to_string(info.param.nx) + "x" + std::to_string(info.param.ny) + "x" +
                                  std::to_string(info.param.nz);
                         });

// The side of each quad, from its centroid (the reference): 1..6 on the planes x = 0, x = nx, ..., 0 inside.
TEST(Grid, LabelSidesLabelsEachBoundaryQuadByItsSide) {
  const HexMesh mesh = make_grid({.nx = 2, .ny = 3, .nz = 4, .label_sides = true});
  const Vec3 extent(2, 3, 4);
  for (QuadHandle q : mesh.topology().quads()) {
    const Vec3 c = mesh.centroid(q);
    int side = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (c[axis] == 0.0) side = 1 + 2 * axis;
      if (c[axis] == extent[axis]) side = 2 + 2 * axis;
    }
    EXPECT_EQ(mesh.quad_label(q), side) << c.transpose();
  }
  EXPECT_FALSE(make_grid({.nx = 2}).has_quad_labels());
}

TEST(Grid, SpacingAndOriginPlaceTheVertices) {
  const HexMesh mesh = make_grid({.nx = 2, .ny = 3, .nz = 4, .spacing = {0.5, 2.0, 1.5}, .origin = {1, -1, 3}});
  const auto corners = mesh.hex_corners(HexHandle(0));
  EXPECT_EQ(corners[0], Vec3(1, -1, 3));
  EXPECT_EQ(corners[6], Vec3(1.5, 1, 4.5));
  Vec3 low = mesh.position(VertexHandle(0)), high = low;
  for (VertexHandle v : mesh.topology().vertices()) {
    low = low.cwiseMin(mesh.position(v));
    high = high.cwiseMax(mesh.position(v));
  }
  EXPECT_EQ(low, Vec3(1, -1, 3));
  EXPECT_EQ(high, Vec3(2, 5, 9));
  for (HexHandle h : mesh.topology().hexes()) EXPECT_NEAR(min_corner_jacobian(mesh, h), 0.5 * 2.0 * 1.5, 1e-12);
}

TEST(Grid, JitterKeepsEveryCornerJacobianPositive) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const HexMesh mesh = make_grid({.nx = 6, .ny = 5, .nz = 4, .spacing = {1.0, 0.5, 2.0}, .jitter = 0.16, .seed = seed});
    for (HexHandle h : mesh.topology().hexes()) ASSERT_GT(min_corner_jacobian(mesh, h), 0.0) << "seed " << seed;
  }
}

TEST(Grid, JitterMovesOnlyInteriorVerticesAndIsDeterministicPerSeed) {
  const GridOptions options{.nx = 4, .ny = 3, .nz = 5, .jitter = 0.1, .seed = 42};
  const HexMesh plain = make_grid({.nx = 4, .ny = 3, .nz = 5});
  const HexMesh a = make_grid(options);
  const HexMesh b = make_grid(options);
  GridOptions other_seed = options;
  other_seed.seed = 43;
  const HexMesh c = make_grid(other_seed);
  std::set<VertexHandle> on_boundary;
  for (QuadHandle q : plain.topology().boundary_quads())
    for (VertexHandle v : plain.topology().quad_vertices(q)) on_boundary.insert(v);
  int moved = 0, differ = 0;
  for (VertexHandle v : plain.topology().vertices()) {
    EXPECT_EQ(a.position(v), b.position(v));
    const Vec3 offset = a.position(v) - plain.position(v);
    if (on_boundary.count(v)) {
      EXPECT_EQ(offset, Vec3::Zero());
    }
    EXPECT_LE(offset.cwiseAbs().maxCoeff(), 0.1);
    moved += offset != Vec3::Zero();
    differ += a.position(v) != c.position(v);
  }
  EXPECT_EQ(moved, 3 * 2 * 4);  // the interior vertices
  EXPECT_EQ(differ, 3 * 2 * 4);
}

void expect_rejected(const GridOptions& options, const std::string& named) {
  try {
    (void)make_grid(options);
    ADD_FAILURE() << "no exception for " << named;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
  }
}

TEST(Grid, RejectsBadOptionsNamingTheValue) {
  expect_rejected({.nx = 0}, "nx = 0");
  expect_rejected({.ny = -2}, "ny = -2");
  expect_rejected({.nz = 0}, "nz = 0");
  expect_rejected({.spacing = {1, 0, 1}}, "spacing.y");
  expect_rejected({.jitter = 0.2}, "jitter");
  expect_rejected({.jitter = -0.1}, "jitter");
  // Not finite: inf passed "> 0", and NaN positions came out (review).
  expect_rejected({.spacing = {1, std::numeric_limits<double>::infinity(), 1}}, "spacing.y is not finite");
  expect_rejected({.origin = {std::numeric_limits<double>::quiet_NaN(), 0, 0}}, "origin.x is not finite");
}

}  // namespace
}  // namespace hexdual
