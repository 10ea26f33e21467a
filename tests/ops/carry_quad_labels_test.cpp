// Boundary-face labels (boundary conditions) through the operations: an atomic pillow on a labelled
// boundary quad moves the label to the new boundary quad and its inverse moves it back, undo restores it,
// and a label with no successor is counted as lost. Reference: the label each boundary position had before.
#include "hexdual/ops/carry_quad_labels.h"

#include <gtest/gtest.h>

#include <map>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/journal.h"
#include "ops_test_support.h"

namespace hexdual {
namespace {

// The centroid of a quad, rounded, as a key that survives the rebuilding of quads.
std::array<long, 3> place_of(const HexMesh& mesh, QuadHandle q) {
  const Vec3 c = mesh.centroid(q) * 1000.0;
  return {std::lround(c.x()), std::lround(c.y()), std::lround(c.z())};
}

// The label of every boundary quad, by place; and the number of labelled interior quads.
std::map<std::array<long, 3>, int> boundary_labels(const HexMesh& mesh) {
  std::map<std::array<long, 3>, int> labels;
  for (QuadHandle q : mesh.topology().boundary_quads()) labels[place_of(mesh, q)] = mesh.quad_label(q);
  return labels;
}

int labelled_interior_quads(const HexMesh& mesh) {
  int n = 0;
  for (QuadHandle q : mesh.topology().quads()) n += mesh.topology().num_quad_hexes(q) == 2 && mesh.quad_label(q) != 0;
  return n;
}

// A 2x2x2 grid whose boundary quads are labelled by side: 1 + (axis of the normal) * 2 + (high side).
HexMesh labelled_grid() {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const Vec3 c = mesh.centroid(q);
    for (int axis = 0; axis < 3; ++axis)
      if (c[axis] == 0.0 || c[axis] == 2.0) mesh.set_quad_label(q, 1 + 2 * axis + (c[axis] == 2.0 ? 1 : 0));
  }
  return mesh;
}

QuadHandle boundary_quad_at(const HexMesh& mesh, const Vec3& centroid) {
  for (QuadHandle q : mesh.topology().boundary_quads())
    if ((mesh.centroid(q) - centroid).norm() < 1e-9) return q;
  return QuadHandle();
}

TEST(CarryQuadLabels, APillowOnALabelledBoundaryQuadMovesTheLabelToTheNewBoundaryQuadAndBack) {
  HexMesh mesh = labelled_grid();
  const auto before = boundary_labels(mesh);
  const QuadHandle top = boundary_quad_at(mesh, Vec3(0.5, 0.5, 2.0));
  ASSERT_TRUE(top.is_valid());
  ASSERT_EQ(mesh.quad_label(top), 6);
  const TopologyChange change = atomic_pillow(mesh, top);
  EXPECT_TRUE(change.lost_quad_labels.empty());
  EXPECT_EQ(boundary_labels(mesh), before);     // the boundary quad at (0.5, 0.5, 2) is a new one, labelled 6
  EXPECT_EQ(mesh.quad_label(top), 0);           // the old one is inside now
  EXPECT_NE(boundary_quad_at(mesh, Vec3(0.5, 0.5, 2.0)), top);
  EXPECT_EQ(labelled_interior_quads(mesh), 0);
  const TopologyChange back = atomic_pillow_inverse(mesh, change.created_hexes[0]);
  EXPECT_TRUE(back.lost_quad_labels.empty());
  EXPECT_EQ(boundary_labels(mesh), before);
  EXPECT_EQ(labelled_interior_quads(mesh), 0);
}

// Both quads of a pillow on the boundary labelled: the boundary one (6, the side's) and the one inside (9,
// an internal surface). Undoing the pillow leaves one quad there, on the boundary: it keeps the boundary's
// label, and the internal surface's label is the one lost.
TEST(CarryQuadLabels, UndoingAPillowWhoseTwoQuadsAreLabelledKeepsTheBoundaryLabel) {
  HexMesh mesh = labelled_grid();
  const auto before = boundary_labels(mesh);
  const QuadHandle top = boundary_quad_at(mesh, Vec3(0.5, 0.5, 2.0));
  const TopologyChange change = atomic_pillow(mesh, top);
  ASSERT_EQ(mesh.topology().num_quad_hexes(top), 2u);  // the old quad, inside now
  mesh.set_quad_label(top, 9);
  const TopologyChange back = atomic_pillow_inverse(mesh, change.created_hexes[0]);
  EXPECT_EQ(back.lost_quad_labels, std::vector<int>{9});
  EXPECT_EQ(boundary_labels(mesh), before);
  EXPECT_EQ(labelled_interior_quads(mesh), 0);
}

TEST(CarryQuadLabels, UndoAndRedoRestoreTheLabelsExactly) {
  HexMesh mesh = labelled_grid();
  test::expect_exact_undo_redo(mesh, [&] { return atomic_pillow(mesh, boundary_quad_at(mesh, Vec3(1.5, 0.0, 0.5))); });
}

TEST(CarryQuadLabels, ALabelOnAnInteriorQuadThatAFaceShrinkRemovesIsCountedAsLost) {
  HexMesh mesh = make_grid({.nx = 2});
  QuadHandle interior;
  for (QuadHandle q : mesh.topology().quads())
    if (mesh.topology().num_quad_hexes(q) == 2) interior = q;
  mesh.set_quad_label(interior, 4);  // an internal surface
  const TopologyChange change = face_shrink(mesh, interior);
  EXPECT_EQ(change.lost_quad_labels, std::vector<int>{4});
  EXPECT_FALSE(mesh.topology().is_alive(interior));
}

TEST(CarryQuadLabels, AStepOfARunInStepsAlsoCarriesWhatTheRunsAroundItDidBefore) {
  // A plain run that pillows, then runs a face shrink in steps: the pillow's labels are carried too (by the
  // step, which reads back through the runs it is nested in), as when the two run one by one.
  const auto lines = [](HexMesh& mesh, bool nested) {
    if (!nested) {
      (void)apply_operation(mesh, parse_operation("ap quad:0"));
      return apply_operation(mesh, parse_operation("fs quad:1")).lost_quad_labels.size();
    }
    return all_or_nothing(mesh, [&] {
      (void)apply_operation(mesh, parse_operation("ap quad:0"));
      return all_or_nothing_in_steps(mesh, [&] { return apply_operation(mesh, parse_operation("fs quad:1")); });
    }).lost_quad_labels.size();
  };
  HexMesh one_by_one = make_grid({.nx = 2, .ny = 2, .nz = 2, .label_sides = true});
  HexMesh nested = one_by_one;
  EXPECT_EQ(lines(nested, true), lines(one_by_one, false));
  EXPECT_EQ(test::fingerprint(nested), test::fingerprint(one_by_one));
  for (QuadHandle q : nested.topology().boundary_quads()) EXPECT_NE(nested.quad_label(q), 0) << q.index();
}

TEST(CarryQuadLabels, AMeshWithoutQuadLabelsGetsNone) {
  HexMesh mesh = make_grid({.nx = 2});
  const TopologyChange change = atomic_pillow(mesh, mesh.topology().boundary_quads().front());
  EXPECT_TRUE(change.lost_quad_labels.empty());
  EXPECT_FALSE(mesh.has_quad_labels());
}

}  // namespace
}  // namespace hexdual
