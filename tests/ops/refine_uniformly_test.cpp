// Uniform refinement by dicing every sheet: a grid refined is the finer grid (topology and positions, built
// independently), each hex of a jittered grid and of a state that is not a cell complex into parts^3,
// labels, the net change, refusals.
#include "hexdual/ops/refine_uniformly.h"

#include <gtest/gtest.h>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/isomorphism.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;

TEST(RefineUniformly, AGridRefinedIsTheFinerGrid) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 3, .nz = 1, .spacing = {1.0, 2.0, 3.0}});
  const TopologyChange change = refine_uniformly(mesh, 3);
  const HexMesh finer = make_grid({.nx = 6, .ny = 9, .nz = 3, .spacing = {1.0 / 3, 2.0 / 3, 1.0}});
  EXPECT_EQ(counts(mesh), counts(finer));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, finer, 1e-12).has_value());
  // The net change: every original hex, quad and edge went (each was cut), the 8 original vertices... all
  // of them stayed; what was made is what there is now beyond the original vertices.
  EXPECT_EQ(change.deleted_hexes.size(), 6u);
  EXPECT_EQ(change.created_hexes.size(), 6u * 27);
  EXPECT_EQ(change.replaced_hexes.size(), 6u);
  EXPECT_TRUE(change.deleted_vertices.empty());
  EXPECT_EQ(change.created_vertices.size(), mesh.topology().num_vertices() - 3u * 4 * 2);
  EXPECT_EQ(change.created_quads.size(), mesh.topology().num_quads());
  for (const auto& [original, piece] : change.replaced_hexes) {
    EXPECT_FALSE(mesh.topology().is_alive(original) && original == piece);
    EXPECT_TRUE(mesh.topology().is_alive(piece));
  }
}

TEST(RefineUniformly, EveryHexBecomesPartsCubedInAnyState) {
  // A jittered labelled grid, then an atomic pillow (two hexes sharing 5 quads): each hex of it into 8.
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.15, .seed = 4, .label_sides = true});
  for (HexHandle h : mesh.topology().hexes()) mesh.set_hex_label(h, 1 + static_cast<int>(h.index() % 3));
  (void)atomic_pillow(mesh, test::quad_between(mesh, HexHandle(0), HexHandle(1)));
  std::map<int, std::size_t> labels;
  for (HexHandle h : mesh.topology().hexes()) ++labels[mesh.hex_label(h)];
  const std::size_t hexes = mesh.topology().num_hexes();
  const std::size_t sheets = HexDual::build(mesh.topology()).num_sheets();
  const TopologyChange change = refine_uniformly(mesh, 2);
  EXPECT_EQ(mesh.topology().num_hexes(), 8 * hexes);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), 2 * sheets);
  std::map<int, std::size_t> after;
  for (HexHandle h : mesh.topology().hexes()) ++after[mesh.hex_label(h)];
  for (auto& [label, count] : labels) count *= 8;
  EXPECT_EQ(after, labels);
  EXPECT_TRUE(change.lost_quad_labels.empty());
  for (QuadHandle q : mesh.topology().boundary_quads()) EXPECT_NE(mesh.quad_label(q), 0);
}

TEST(RefineUniformly, JitteredHexesStayValid) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.15, .seed = 8});
  (void)refine_uniformly(mesh, 3);
  EXPECT_EQ(mesh.topology().num_hexes(), 27u * 27);
  EXPECT_EQ(summarize_scaled_jacobian(mesh).num_inverted, 0u);
  EXPECT_TRUE(test::topology_errors(mesh).empty());
}

TEST(RefineUniformly, RefusalsChangeNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const std::string before = fingerprint(mesh);
  for (const int parts : {1, 0, -2, max_refine_parts + 1}) {
    try {
      (void)refine_uniformly(mesh, parts);
      ADD_FAILURE() << parts;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "parts-in-range");
    }
  }
  EXPECT_EQ(fingerprint(mesh), before);
}

}  // namespace
}  // namespace hexdual
