// Tests of validate(): clean meshes and one broken state per check. Every expected number is counted by
// hand in the comment beside it, never taken from the code under test.
#include "hexdual/validate/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"
#include "test_support.h"

namespace hexdual {
namespace {

using Cell = std::array<int, 3>;

// ---- meshes written out point by point ------------------------------------------------------------------

/// Adds an axis-aligned box hex with corners in VTK order; its points are merged later by weld().
void add_box(HexMeshSource& source, const Vec3& low, const Vec3& size = Vec3(1, 1, 1)) {
  const auto first = static_cast<std::uint32_t>(source.points.size());
  for (int k = 0; k < 2; ++k)
    for (const auto& [i, j] : std::array<std::pair<int, int>, 4>{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}})
      source.points.push_back(low + Vec3(i * size.x(), j * size.y(), k * size.z()));
  source.hexes.push_back({first, first + 1, first + 2, first + 3, first + 4, first + 5, first + 6, first + 7});
}

/// Merges points with identical coordinates (the test's own vertex identification) and drops unused ones.
HexMeshSource weld(const HexMeshSource& source) {
  HexMeshSource result;
  std::map<std::tuple<double, double, double>, std::uint32_t> index_of;
  for (const auto& hex : source.hexes) {
    std::array<std::uint32_t, 8> corners;
    for (int c = 0; c < 8; ++c) {
      const Vec3& p = source.points[hex[c]];
      const auto [it, is_new] = index_of.try_emplace({p.x(), p.y(), p.z()}, result.points.size());
      if (is_new) result.points.push_back(p);
      corners[c] = it->second;
    }
    result.hexes.push_back(corners);
  }
  return result;
}

/// A grid of unit cubes over the cells (i, j, k) with i < nx, j < ny, k < nz that `keep` accepts.
template <class Keep>
HexMeshSource grid(int nx, int ny, int nz, Keep keep) {
  HexMeshSource source;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (keep(Cell{i, j, k})) add_box(source, Vec3(i, j, k));
  return weld(source);
}

HexMeshSource grid(int nx, int ny, int nz) {
  return grid(nx, ny, nz, [](Cell) { return true; });
}

HexMesh build(const HexMeshSource& source) {
  BuildResult built = build_hex_mesh(source);
  EXPECT_TRUE(built.findings.empty());
  return std::move(built.mesh);
}

// ---- meshes built by hand through the kernel ----------------------------------------------------------

EdgeHandle edge_between(const HexMesh& mesh, VertexHandle a, VertexHandle b) {
  for (EdgeHandle e : mesh.topology().edges_at_vertex(a)) {
    const auto ends = mesh.topology().edge_vertices(e);
    if (ends[0] == b || ends[1] == b) return e;
  }
  return {};
}

/// A quad on four vertices, reusing the edges that exist (the first found) and making the others.
QuadHandle quad_on(HexMesh& mesh, const std::array<VertexHandle, 4>& v) {
  std::array<EdgeHandle, 4> sides;
  for (int i = 0; i < 4; ++i) {
    sides[i] = edge_between(mesh, v[i], v[(i + 1) % 4]);
    if (!sides[i].is_valid()) sides[i] = mesh.add_edge(v[i], v[(i + 1) % 4]);
  }
  return mesh.add_quad(v, sides);
}

std::array<VertexHandle, 8> unit_cube_vertices(HexMesh& mesh, const Vec3& low) {
  std::array<VertexHandle, 8> v;
  for (int c = 0; c < 8; ++c) {
    const double x = (c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0;
    const double y = (c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0;
    const double z = c >= 4 ? 1 : 0;
    v[c] = mesh.add_vertex(low + Vec3(x, y, z));
  }
  return v;
}

std::array<QuadHandle, 6> faces_on(HexMesh& mesh, const std::array<VertexHandle, 8>& v) {
  std::array<QuadHandle, 6> quads;
  for (int f = 0; f < 6; ++f) {
    const auto& c = reference_hex::face_corners[f];
    quads[f] = quad_on(mesh, {v[c[0]], v[c[1]], v[c[2]], v[c[3]]});
  }
  return quads;
}

/// The atomic-pillow state on the top face of a unit cube (as in hex_topology_test.cpp, with positions):
/// cube H; Q1 = H's top face, on H and P1; Q2 on the same vertices and edges, on P2 only; P1 and P2 on the
/// same 8 vertices, sharing 5 quads.
struct PillowMesh {
  HexMesh mesh;
  HexHandle cube, p1, p2;
  QuadHandle q1, q2;
};

PillowMesh pillow_mesh() {
  PillowMesh s;
  HexMesh& m = s.mesh;
  const std::array<VertexHandle, 8> v = unit_cube_vertices(m, Vec3::Zero());
  std::array<VertexHandle, 4> up;
  for (int i = 0; i < 4; ++i) up[i] = m.add_vertex(m.position(v[4 + i]) + Vec3(0, 0, 0.5));
  const std::array<QuadHandle, 6> cube_faces = faces_on(m, v);
  s.cube = m.add_hex(v, cube_faces);
  s.q1 = cube_faces[5];
  const auto q1_edges = m.topology().quad_edges(s.q1);
  const auto q1_vertices = m.topology().quad_vertices(s.q1);
  s.q2 = m.add_quad({q1_vertices[0], q1_vertices[1], q1_vertices[2], q1_vertices[3]},
                    {q1_edges[0], q1_edges[1], q1_edges[2], q1_edges[3]});
  const std::array<VertexHandle, 8> pv{v[4], v[5], v[6], v[7], up[0], up[1], up[2], up[3]};
  std::array<QuadHandle, 6> p1_faces;
  for (int f = 0; f < 6; ++f) {
    const auto& c = reference_hex::face_corners[f];
    p1_faces[f] = f == 4 ? s.q1 : quad_on(m, {pv[c[0]], pv[c[1]], pv[c[2]], pv[c[3]]});
  }
  s.p1 = m.add_hex(pv, p1_faces);
  std::array<QuadHandle, 6> p2_faces = p1_faces;
  p2_faces[4] = s.q2;
  s.p2 = m.add_hex(pv, p2_faces);
  return s;
}

template <class H>
bool names(const Finding& f, H h) {
  if constexpr (std::is_same_v<H, HexHandle>) return std::ranges::find(f.hexes, h) != f.hexes.end();
  if constexpr (std::is_same_v<H, QuadHandle>) return std::ranges::find(f.quads, h) != f.quads.end();
  if constexpr (std::is_same_v<H, EdgeHandle>) return std::ranges::find(f.edges, h) != f.edges.end();
  if constexpr (std::is_same_v<H, VertexHandle>) return std::ranges::find(f.vertices, h) != f.vertices.end();
}

const Finding* first_with(const ValidationReport& report, std::string_view code) {
  for (const Finding& f : report.findings)
    if (f.code == code) return &f;
  return nullptr;
}

std::string codes(const ValidationReport& report) {
  std::string result;
  for (const CodeCount& c : report.counts) result += c.code + " x" + std::to_string(c.count) + "\n";
  return result;
}

// ---- clean meshes ---------------------------------------------------------------------------------------

TEST(Validate, CleanGridIsValidWithHandCountedStatistics) {
  const HexMesh mesh = build(grid(2, 2, 2));
  const ValidationReport report = validate(mesh);
  EXPECT_TRUE(report.valid) << codes(report);
  EXPECT_TRUE(report.findings.empty());
  const MeshStatistics& s = report.statistics;
  // 3x3x3 points; edges 3 directions x 3x3 lines x 2; quads 3 directions x 3 planes x 4; 8 hexes.
  EXPECT_EQ(s.num_vertices, 27u);
  EXPECT_EQ(s.num_edges, 54u);
  EXPECT_EQ(s.num_quads, 36u);
  EXPECT_EQ(s.num_hexes, 8u);
  EXPECT_EQ(s.num_boundary_quads, 24u);   // 6 sides x 4
  EXPECT_EQ(s.num_interior_vertices, 1u);  // the centre point
  EXPECT_EQ(s.num_components, 1u);
  EXPECT_EQ(s.euler_characteristic, 1);  // 27 - 54 + 36 - 8
  ASSERT_EQ(s.boundary_components.size(), 1u);
  EXPECT_EQ(s.boundary_components[0].num_vertices, 26u);  // 27 less the centre
  EXPECT_EQ(s.boundary_components[0].num_edges, 48u);     // 6 sides x 12 edges each / 2 + ... = 54 - 6 interior
  EXPECT_EQ(s.boundary_components[0].num_quads, 24u);
  EXPECT_EQ(s.boundary_components[0].euler_characteristic, 2);
  EXPECT_EQ(s.hex_parity, "even");
  EXPECT_EQ(s.num_vertices_off_hexes + s.num_edges_off_hexes + s.num_quads_off_hexes, 0u);
  EXPECT_EQ(s.quality.min_scaled_jacobian, 1.0);
  EXPECT_EQ(s.quality.mean_scaled_jacobian, 1.0);
  EXPECT_EQ(s.quality.num_inverted, 0u);
}

TEST(Validate, SingleCubeIsValidAndOdd) {
  const ValidationReport report = validate(test::unit_cube());
  EXPECT_TRUE(report.valid) << codes(report);
  EXPECT_EQ(report.statistics.hex_parity, "odd");
  EXPECT_EQ(report.statistics.num_interior_vertices, 0u);
  EXPECT_EQ(report.statistics.euler_characteristic, 1);  // 8 - 12 + 6 - 1
}

TEST(Validate, TwoSeparateCubesAreTwoComponentsWithSphereBoundaries) {
  HexMeshSource source;
  add_box(source, Vec3(0, 0, 0));
  add_box(source, Vec3(2, 0, 0));
  const ValidationReport report = validate(build(weld(source)));
  EXPECT_TRUE(report.valid) << codes(report);
  EXPECT_EQ(report.statistics.num_components, 2u);
  EXPECT_EQ(report.statistics.euler_characteristic, 2);  // 16 - 24 + 12 - 2
  ASSERT_EQ(report.statistics.boundary_components.size(), 2u);
  for (const auto& component : report.statistics.boundary_components) {
    EXPECT_EQ(component.num_quads, 6u);
    EXPECT_EQ(component.euler_characteristic, 2);  // 8 - 12 + 6
  }
}

TEST(Validate, HexRingIsASolidTorus) {
  // 4x4x1 cells less the middle 2x2: 12 hexes. Per layer 24 points (25 less the hole's centre) and 36
  // edges (18 along x, 18 along y); so V = 48, E = 2 x 36 + 24 vertical = 96, F = 2 x 12 + 36 = 60, H = 12.
  const auto ring = [](Cell c) { return !(c[0] >= 1 && c[0] <= 2 && c[1] >= 1 && c[1] <= 2); };
  const ValidationReport report = validate(build(grid(4, 4, 1, ring)));
  EXPECT_TRUE(report.valid) << codes(report);
  const MeshStatistics& s = report.statistics;
  EXPECT_EQ(s.num_vertices, 48u);
  EXPECT_EQ(s.num_edges, 96u);
  EXPECT_EQ(s.num_quads, 60u);
  EXPECT_EQ(s.num_hexes, 12u);
  EXPECT_EQ(s.euler_characteristic, 0);
  EXPECT_EQ(s.num_interior_vertices, 0u);
  EXPECT_EQ(s.num_boundary_quads, 48u);  // 12 top + 12 bottom + 16 outer + 8 inner sides
  ASSERT_EQ(s.boundary_components.size(), 1u);
  EXPECT_EQ(s.boundary_components[0].euler_characteristic, 0);  // 48 - 96 + 48
  EXPECT_EQ(s.num_components, 1u);
}

// ---- broken states --------------------------------------------------------------------------------------

TEST(Validate, AtomicPillowIsNotACellComplex) {
  const PillowMesh s = pillow_mesh();
  const ValidationReport report = validate(s.mesh);
  EXPECT_FALSE(report.valid);
  ASSERT_TRUE(report.has("hexes-share-identical-vertices")) << codes(report);
  EXPECT_EQ(report.count("hexes-share-identical-vertices"), 1u);  // P1 and P2
  const Finding* same_hexes = first_with(report, "hexes-share-identical-vertices");
  EXPECT_TRUE(names(*same_hexes, s.p1) && names(*same_hexes, s.p2));
  ASSERT_TRUE(report.has("quads-share-identical-vertices"));
  EXPECT_EQ(report.count("quads-share-identical-vertices"), 1u);  // Q1 and Q2
  const Finding* same_quads = first_with(report, "quads-share-identical-vertices");
  EXPECT_TRUE(names(*same_quads, s.q1) && names(*same_quads, s.q2));
  // P1 and P2 share all 8 vertices; H and P2 share Q1's 4 vertices but not a quad. H and P1 are fine.
  EXPECT_EQ(report.count("hexes-meet-in-more-than-one-cell"), 2u);
  EXPECT_TRUE(report.has("face-on-more-than-two-hexes"));  // Q1's vertex set bounds H, P1 and P2
  EXPECT_FALSE(report.has("dead-handle"));
  // Counts by hand: 12 vertices, 20 edges, 12 quads, 3 hexes.
  EXPECT_EQ(report.statistics.euler_characteristic, 12 - 20 + 12 - 3);
}

TEST(Validate, DanglingQuadIsReported) {
  HexMesh mesh = test::unit_cube();
  // A fin on the cube's top edge from corner 4 (0,0,1) to corner 5 (1,0,1), standing up to z = 2.
  const VertexHandle a = mesh.add_vertex(Vec3(1, 0, 2));
  const VertexHandle b = mesh.add_vertex(Vec3(0, 0, 2));
  const QuadHandle fin = quad_on(mesh, {VertexHandle(4), VertexHandle(5), a, b});
  const ValidationReport report = validate(mesh);
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("dangling-quad"), 1u) << codes(report);
  EXPECT_TRUE(names(*first_with(report, "dangling-quad"), fin));
  EXPECT_FALSE(report.has("dangling-edge"));  // the fin's new edges are on the fin
  EXPECT_EQ(report.statistics.num_quads_off_hexes, 1u);
  EXPECT_EQ(report.statistics.num_vertices_off_hexes, 2u);
  EXPECT_EQ(report.statistics.num_edges_off_hexes, 3u);  // the fin's three new edges
}

TEST(Validate, DanglingEdgeAndVertexAreReported) {
  HexMesh mesh = test::unit_cube();
  const EdgeHandle diagonal = mesh.add_edge(VertexHandle(0), VertexHandle(6));
  const VertexHandle loose = mesh.add_vertex(Vec3(5, 5, 5));
  const ValidationReport report = validate(mesh);
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("dangling-edge"), 1u) << codes(report);
  EXPECT_TRUE(names(*first_with(report, "dangling-edge"), diagonal));
  ASSERT_EQ(report.count("dangling-vertex"), 1u);
  EXPECT_TRUE(names(*first_with(report, "dangling-vertex"), loose));
  EXPECT_EQ(report.statistics.num_interior_vertices, 1u);  // the loose vertex is on no boundary quad
}

TEST(Validate, CubesSharingOnlyAnEdgeAreNonManifold) {
  HexMeshSource source;
  add_box(source, Vec3(0, 0, 0));
  add_box(source, Vec3(1, 1, 0));  // shares the edge x = 1, y = 1, z in [0, 1]
  const ValidationReport report = validate(build(weld(source)));
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.count("non-manifold-edge"), 1u) << codes(report);
  EXPECT_EQ(report.count("boundary-edge-not-on-two-quads"), 1u);  // on 4 boundary quads
  EXPECT_EQ(report.count("non-manifold-vertex"), 2u);  // both ends of the edge
  EXPECT_FALSE(report.has("hexes-meet-in-more-than-one-cell"));  // they share one edge: a cell complex
  EXPECT_EQ(report.statistics.num_components, 2u);
}

TEST(Validate, CubesSharingOnlyAVertexAreNonManifold) {
  HexMeshSource source;
  add_box(source, Vec3(0, 0, 0));
  add_box(source, Vec3(1, 1, 1));  // shares the point (1, 1, 1)
  const ValidationReport report = validate(build(weld(source)));
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.count("non-manifold-vertex"), 1u) << codes(report);
  EXPECT_EQ(report.count("boundary-vertex-not-one-umbrella"), 1u);
  EXPECT_FALSE(report.has("non-manifold-edge"));
  EXPECT_FALSE(report.has("boundary-edge-not-on-two-quads"));
  // The boundary: two spheres through the shared vertex, each 8 - 12 + 6.
  ASSERT_EQ(report.statistics.boundary_components.size(), 2u);
  EXPECT_EQ(report.statistics.boundary_components[0].euler_characteristic, 2);
}

TEST(Validate, InvertedHexIsReportedWithItsNeighbour) {
  HexMeshSource source = grid(2, 1, 1);
  // Hex 1 with top and bottom swapped: the same cell, mirrored in z.
  auto& h = source.hexes[1];
  h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  const ValidationReport report = validate(build(source));
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("inverted-hex"), 1u) << codes(report);
  EXPECT_TRUE(names(*first_with(report, "inverted-hex"), HexHandle(1)));
  ASSERT_EQ(report.count("inconsistent-orientation"), 1u);  // across the one shared quad
  const Finding* orientation = first_with(report, "inconsistent-orientation");
  EXPECT_TRUE(names(*orientation, HexHandle(0)) && names(*orientation, HexHandle(1)));
  EXPECT_EQ(report.statistics.quality.num_inverted, 1u);
  EXPECT_EQ(report.statistics.quality.min_scaled_jacobian, -1.0);
}

TEST(Validate, DegenerateHexIsReported) {
  HexMeshSource source = grid(1, 1, 1);
  source.points[source.hexes[0][7]] = source.points[source.hexes[0][6]];
  const ValidationReport report = validate(build(source));
  EXPECT_EQ(report.count("degenerate-hex"), 1u) << codes(report);
  EXPECT_EQ(report.statistics.quality.num_degenerate, 1u);
}

TEST(Validate, CrackedCubeBoundaryIsNotClosed) {
  // A cube whose y- face (0,1,5,4) uses a second edge on corners 0-1: the bottom face keeps the first.
  // Each of the two edges 0-1 then bounds one boundary quad: the boundary has a slit.
  HexMesh mesh;
  const std::array<VertexHandle, 8> v = unit_cube_vertices(mesh, Vec3::Zero());
  std::array<QuadHandle, 6> faces;
  for (int f : {0, 1, 3, 4, 5}) {
    const auto& c = reference_hex::face_corners[f];
    faces[f] = quad_on(mesh, {v[c[0]], v[c[1]], v[c[2]], v[c[3]]});
  }
  const EdgeHandle second = mesh.add_edge(v[0], v[1]);
  faces[2] = mesh.add_quad({v[0], v[1], v[5], v[4]},
                           {second, edge_between(mesh, v[1], v[5]), edge_between(mesh, v[5], v[4]),
                            edge_between(mesh, v[4], v[0])});
  mesh.add_hex(v, faces);
  const ValidationReport report = validate(mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.count("boundary-edge-not-on-two-quads"), 2u) << codes(report);
  EXPECT_EQ(report.count("edges-share-identical-vertices"), 1u);
  EXPECT_TRUE(names(*first_with(report, "edges-share-identical-vertices"), second));
}

TEST(Validate, FindingsAreCappedPerCodeWithExactCounts) {
  HexMesh mesh = test::unit_cube();
  for (int i = 0; i < 10; ++i) mesh.add_vertex(Vec3(10 + i, 0, 0));
  const ValidationReport report = validate(mesh, {.max_findings_per_code = 3});
  EXPECT_EQ(report.count("dangling-vertex"), 10u);
  EXPECT_EQ(std::ranges::count_if(report.findings, [](const Finding& f) { return f.code == "dangling-vertex"; }), 3);
  const Finding* summary = first_with(report, "more-findings-not-listed");
  ASSERT_NE(summary, nullptr);
  EXPECT_NE(summary->message.find("7 more"), std::string::npos) << summary->message;
}

TEST(Validate, HexesSharingTwoQuadsMeetInMoreThanOneCell) {
  // A = the unit cube; B = (2, 3, n2, 1, 6, 7, n6, 5) takes A's x+ face (1,2,6,5) as its x- face and A's
  // y+ face (3,7,6,2) as its y- face: the two share 6 vertices and 2 quads.
  HexMeshSource source;
  add_box(source, Vec3(0, 0, 0));
  source.points.emplace_back(2, 2, 0);  // n2 = 8
  source.points.emplace_back(2, 2, 1);  // n6 = 9
  source.hexes.push_back({2, 3, 8, 1, 6, 7, 9, 5});
  const ValidationReport report = validate(build(source));
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.count("hexes-meet-in-more-than-one-cell"), 1u) << codes(report);
  const Finding* meeting = first_with(report, "hexes-meet-in-more-than-one-cell");
  EXPECT_EQ(meeting->vertices.size(), 6u);
  EXPECT_TRUE(names(*meeting, HexHandle(0)) && names(*meeting, HexHandle(1)));
}

TEST(Validate, DanglingQuadMakesItsEdgeNonManifold) {
  HexMesh mesh = test::unit_cube();
  const VertexHandle a = mesh.add_vertex(Vec3(1, 0, 2));
  const VertexHandle b = mesh.add_vertex(Vec3(0, 0, 2));
  quad_on(mesh, {VertexHandle(4), VertexHandle(5), a, b});
  const EdgeHandle top = edge_between(mesh, VertexHandle(4), VertexHandle(5));
  const ValidationReport report = validate(mesh);
  // Edge 4-5 carries the cube's two faces and the fin: no single fan between two boundary quads. The fin's
  // three free edges are each a fan of one quad that is on no hex.
  EXPECT_EQ(report.count("non-manifold-edge"), 4u) << codes(report);
  bool top_reported = false;
  for (const Finding& f : report.findings)
    if (f.code == "non-manifold-edge" && names(f, top)) top_reported = true;
  EXPECT_TRUE(top_reported);
}

TEST(Validate, EarlierFindingsAreCountedAndMakeTheMeshInvalid) {
  HexMeshSource source = grid(1, 1, 1);
  source.hexes.push_back({0, 0, 1, 2, 3, 4, 5, 6});  // a repeated corner: the builder leaves it out
  BuildResult built = build_hex_mesh(source);
  ASSERT_EQ(built.findings.size(), 1u);
  EXPECT_TRUE(validate(built.mesh).valid);
  const ValidationReport report = validate(built.mesh, {}, built.findings);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.count("hex-repeated-vertex"), 1u);
  ASSERT_FALSE(report.findings.empty());
  EXPECT_EQ(report.findings.front().code, "hex-repeated-vertex");
}

TEST(Validate, GeometryChecksCanBeTurnedOff) {
  HexMeshSource source = grid(1, 1, 1);
  auto& h = source.hexes[0];
  h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  const HexMesh mesh = build(source);
  EXPECT_FALSE(validate(mesh).valid);
  const ValidationReport report = validate(mesh, {.check_geometry = false});
  EXPECT_TRUE(report.valid) << codes(report);
  EXPECT_EQ(report.statistics.quality.num_hexes, 0u);  // not computed
}

TEST(Validate, EmptyMeshIsValid) {
  const ValidationReport report = validate(HexMesh());
  EXPECT_TRUE(report.valid);
  EXPECT_EQ(report.statistics.num_components, 0u);
  EXPECT_TRUE(report.statistics.boundary_components.empty());
  EXPECT_EQ(report.statistics.hex_parity, "even");
}

TEST(Validate, LargerGridIsValid) {
  // 10 x 10 x 10 hexes: V = 11^3, E = 3 x 11^2 x 10, F = 3 x 11 x 10^2, H = 10^3; interior points 9^3.
  const ValidationReport report = validate(build(grid(10, 10, 10)));
  EXPECT_TRUE(report.valid) << codes(report);
  EXPECT_EQ(report.statistics.num_vertices, 1331u);
  EXPECT_EQ(report.statistics.num_edges, 3630u);
  EXPECT_EQ(report.statistics.num_quads, 3300u);
  EXPECT_EQ(report.statistics.num_interior_vertices, 729u);
  EXPECT_EQ(report.statistics.num_boundary_quads, 600u);
  EXPECT_EQ(report.statistics.euler_characteristic, 1);
}

}  // namespace
}  // namespace hexdual
