// Flips keep the boundary fixed, so they must keep its labels (boundary conditions) too: every flip that
// occurs in a grid, run in place at the boundary and back, leaves each boundary position with the label it
// had. Reference: the labels by position before the flip.
#include <gtest/gtest.h>

#include <map>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"

namespace hexdual {
namespace {

std::map<std::array<long, 3>, int> boundary_labels(const HexMesh& mesh) {
  std::map<std::array<long, 3>, int> labels;
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const Vec3 c = mesh.centroid(q) * 1000.0;
    labels[{std::lround(c.x()), std::lround(c.y()), std::lround(c.z())}] = mesh.quad_label(q);
  }
  return labels;
}

// A 3x2x2 grid whose boundary quads are labelled 1..(number of boundary quads), each its own.
HexMesh labelled_grid() {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2});
  int label = 0;
  for (QuadHandle q : mesh.topology().boundary_quads()) mesh.set_quad_label(q, ++label);
  return mesh;
}

class FlipQuadLabels : public testing::TestWithParam<const char*> {};

TEST_P(FlipQuadLabels, AFlipAtTheBoundaryAndBackKeepsEveryBoundaryLabel) {
  HexMesh mesh = labelled_grid();
  const auto before = boundary_labels(mesh);
  const std::string side = GetParam();
  const std::vector<FlipPlace> places = find_flip_places(mesh, side);
  ASSERT_FALSE(places.empty());
  const FlipResult there = apply_flip(mesh, places.front());  // the first place: at a corner of the grid
  EXPECT_TRUE(there.change.lost_quad_labels.empty());
  EXPECT_EQ(boundary_labels(mesh), before);
  const std::vector<FlipPlace> back = find_flip_places(mesh, std::string(bern_flip_other_side(side)));
  ASSERT_FALSE(back.empty());
  const FlipResult returned = apply_flip(mesh, back.front());
  EXPECT_TRUE(returned.change.lost_quad_labels.empty());
  EXPECT_EQ(boundary_labels(mesh), before);
  for (QuadHandle q : mesh.topology().quads())
    if (mesh.topology().num_quad_hexes(q) == 2) EXPECT_EQ(mesh.quad_label(q), 0) << "quad " << q.index();
}

INSTANTIATE_TEST_SUITE_P(GridSides, FlipQuadLabels, testing::Values("30", "20", "21"));

}  // namespace
}  // namespace hexdual
