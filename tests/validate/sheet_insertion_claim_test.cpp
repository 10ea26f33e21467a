// The paper's section 4.1: a new sheet that meets less of the dual than a 1-cell leaves a mesh that is not
// conformal, so the atomic pillow is the smallest sheet insertion. Both results are built by hand, as the
// paper describes their primal, in a 3 x 2 x 2 grid whose vertices a = (1,1,1) and b = (2,1,1) are interior:
// - a sheet crossing only the 2-cell dual to edge ab (a small sphere through it, in the 3-cells of a and b):
//   the 2-cell gets a hole, and the primal gains a quad (a, b, b', a') on no hex, whose three other edges
//   aa', a'b', b'b bound only that quad and whose two new vertices a', b' are on no hex;
// - a sheet inside the 3-cell dual to a only: the sphere is a 2-cell of its own, an edge a-a' on no quad
//   with a new vertex a' at its end.
// The validator must call the first a dangling quad and the second a dangling edge, naming them.
#include <gtest/gtest.h>

#include <string>

#include "hexdual/generate/grid.h"
#include "hexdual/validate/validate.h"

namespace hexdual {
namespace {

HexMesh grid_3x2x2() {
  GridOptions options;
  options.nx = 3;
  options.ny = 2;
  options.nz = 2;
  return make_grid(options);
}

VertexHandle vertex_at(const HexMesh& mesh, const Vec3& p) {
  for (VertexHandle v : mesh.topology().vertices())
    if ((mesh.position(v) - p).norm() < 1e-12) return v;
  ADD_FAILURE() << "no vertex at " << p.transpose();
  return {};
}

EdgeHandle edge_between(const HexMesh& mesh, VertexHandle a, VertexHandle b) {
  for (EdgeHandle e : mesh.topology().edges_at_vertex(a)) {
    const auto ends = mesh.topology().edge_vertices(e);
    if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) return e;
  }
  ADD_FAILURE() << "no edge between vertices " << a.index() << " and " << b.index();
  return {};
}

std::string findings_text(const ValidationReport& report) {
  std::string text;
  for (const Finding& f : report.findings) text += "  " + f.code + ": " + f.message + "\n";
  return text;
}

TEST(SheetInsertionClaim, TheGridWithoutAnInsertionIsValid) {
  const HexMesh mesh = grid_3x2x2();
  const ValidationReport report = validate(mesh);
  EXPECT_TRUE(report.valid) << findings_text(report);
  EXPECT_FALSE(report.has("dangling-quad"));
  EXPECT_FALSE(report.has("dangling-edge"));
  // a and b are interior: the edge between them is on 4 quads, each on 2 hexes.
  const EdgeHandle ab = edge_between(mesh, vertex_at(mesh, {1, 1, 1}), vertex_at(mesh, {2, 1, 1}));
  EXPECT_EQ(mesh.topology().edge_valence(ab), 4u);
  for (QuadHandle q : mesh.topology().quads_at_edge(ab)) EXPECT_EQ(mesh.topology().num_quad_hexes(q), 2);
}

TEST(SheetInsertionClaim, ASheetMeetingOnlyADual2CellLeavesADanglingQuad) {
  HexMesh mesh = grid_3x2x2();
  const VertexHandle a = vertex_at(mesh, {1, 1, 1}), b = vertex_at(mesh, {2, 1, 1});
  const EdgeHandle ab = edge_between(mesh, a, b);
  // a' and b' inside hex (1,1,1)-(2,2,2), the region the sphere cuts off the 3-cells of a and b.
  const VertexHandle a2 = mesh.add_vertex({1, 1.25, 1.25}), b2 = mesh.add_vertex({2, 1.25, 1.25});
  const EdgeHandle bb2 = mesh.add_edge(b, b2), b2a2 = mesh.add_edge(b2, a2), a2a = mesh.add_edge(a2, a);
  const QuadHandle dangling = mesh.add_quad({a, b, b2, a2}, {ab, bb2, b2a2, a2a});

  const ValidationReport report = validate(mesh);
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("dangling-quad"), 1u) << findings_text(report);
  // Each new edge bounds the new quad, and each new vertex is on new edges: none of them is on nothing.
  EXPECT_EQ(report.count("dangling-edge"), 0u) << findings_text(report);
  EXPECT_EQ(report.count("dangling-vertex"), 0u) << findings_text(report);
  for (const Finding& f : report.findings) {
    if (f.code != "dangling-quad") continue;
    EXPECT_EQ(f.severity, Severity::error);
    EXPECT_EQ(f.quads, std::vector<QuadHandle>{dangling});
    EXPECT_EQ(f.vertices, (std::vector<VertexHandle>{a, b, b2, a2}));
    EXPECT_NE(f.message.find("quad " + std::to_string(dangling.index())), std::string::npos) << f.message;
  }
}

TEST(SheetInsertionClaim, ASheetMeetingOnlyADual3CellLeavesADanglingEdge) {
  HexMesh mesh = grid_3x2x2();
  const VertexHandle a = vertex_at(mesh, {1, 1, 1});
  // a' inside hex (1,1,1)-(2,2,2), the inside of the sphere in a's 3-cell.
  const VertexHandle a2 = mesh.add_vertex({1.25, 1.25, 1.25});
  const EdgeHandle dangling = mesh.add_edge(a, a2);

  const ValidationReport report = validate(mesh);
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("dangling-edge"), 1u) << findings_text(report);
  EXPECT_EQ(report.count("dangling-quad"), 0u) << findings_text(report);
  EXPECT_EQ(report.count("dangling-vertex"), 0u) << findings_text(report);
  for (const Finding& f : report.findings) {
    if (f.code != "dangling-edge") continue;
    EXPECT_EQ(f.severity, Severity::error);
    EXPECT_EQ(f.edges, std::vector<EdgeHandle>{dangling});
    EXPECT_EQ(f.vertices, (std::vector<VertexHandle>{a, a2}));
    EXPECT_NE(f.message.find("edge " + std::to_string(dangling.index())), std::string::npos) << f.message;
  }
}

}  // namespace
}  // namespace hexdual
