// Helpers for the operation tests: incidence checks, counts, exact undo and redo (and, through
// mesh_fingerprint.h, a full fingerprint of a mesh).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/validate/validate.h"
#include "mesh_fingerprint.h"

namespace hexdual::test {

/// Runs `edit` (a callable that changes `mesh`) through a journal and expects it to change the mesh, its
/// undo to give back the state before exactly, and its redo the state after. Leaves the state after.
template <class Edit>
void expect_exact_undo_redo(HexMesh& mesh, Edit&& edit) {
  const std::string before = fingerprint(mesh);
  Journal journal;
  (void)journal.apply(mesh, "edit", std::forward<Edit>(edit));
  const std::string after = fingerprint(mesh);
  EXPECT_NE(after, before) << "the edit changed nothing";
  journal.undo(mesh);
  EXPECT_EQ(fingerprint(mesh), before) << "undo did not give the state before back";
  journal.redo(mesh);
  EXPECT_EQ(fingerprint(mesh), after) << "redo did not give the state after back";
}

/// The label make_grid's label_sides gives a boundary quad with centroid c on a grid spanning 0 .. size
/// on every axis: 1, 2 at x = 0, size; 3, 4 for y; 5, 6 for z (0 for a point on no side).
inline int grid_side_label(const Vec3& c, double size) {
  for (int axis = 0; axis < 3; ++axis) {
    if (c[axis] == 0.0) return 1 + 2 * axis;
    if (c[axis] == size) return 2 + 2 * axis;
  }
  return 0;
}

/// (vertices, edges, quads, hexes)
inline std::array<long long, 4> counts(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  return {static_cast<long long>(t.num_vertices()), static_cast<long long>(t.num_edges()),
          static_cast<long long>(t.num_quads()), static_cast<long long>(t.num_hexes())};
}

/// The validator's findings that mean the incidences themselves are broken (as opposed to a state that is
/// merely not a cell complex, or badly shaped).
inline std::vector<std::string> broken_incidences(const HexMesh& mesh) {
  static const std::set<std::string> codes{"dead-handle", "edge-repeated-vertex", "quad-repeated-vertex",
                                           "hex-repeated-vertex", "quad-edge-mismatch", "hex-face-mismatch",
                                           "quad-hex-mismatch", "upward-incidence-mismatch"};
  std::vector<std::string> found;
  ValidateOptions options;
  options.check_geometry = false;
  for (const Finding& f : validate(mesh, options).findings)
    if (codes.count(f.code)) found.push_back(f.code + ": " + f.message);
  return found;
}

/// The validator's error codes, geometry left out: empty for a conformal, manifold cell complex.
inline std::vector<std::string> topology_errors(const HexMesh& mesh) {
  ValidateOptions options;
  options.check_geometry = false;
  std::vector<std::string> found;
  for (const Finding& f : validate(mesh, options).findings)
    if (f.severity == Severity::error) found.push_back(f.code + ": " + f.message);
  return found;
}

/// Each hex as the sorted list of its corner positions: equal sets mean the same hexes in space.
inline std::multiset<std::vector<std::tuple<double, double, double>>> hexes_by_position(const HexMesh& mesh) {
  std::multiset<std::vector<std::tuple<double, double, double>>> result;
  for (HexHandle h : mesh.topology().hexes()) {
    std::vector<std::tuple<double, double, double>> corners;
    for (VertexHandle v : mesh.topology().hex_vertices(h)) {
      const Vec3& p = mesh.position(v);
      corners.emplace_back(p.x(), p.y(), p.z());
    }
    std::sort(corners.begin(), corners.end());
    result.insert(corners);
  }
  return result;
}

/// A mesh with a sheet that crosses itself, and an edge of that sheet: a 3x2x2 grid after a face shrink
/// and an open-collapse of a quad of the shrink's ring with one beside it (found by a random search of
/// operation sequences; not a cell complex, as the open-collapse leaves two hexes on one face's vertices).
/// The crossing hexes have 8 of the sheet's edges, the crossing quads all 4 (HexDual's self_intersecting).
inline std::pair<HexMesh, EdgeHandle> self_intersecting_sheet() {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2});
  (void)apply_operation(mesh, parse_operation("fs quad@0.5,0.5,1"));
  (void)apply_operation(mesh, parse_operation("oc quad@1.5,0.5,2 quad@0.875,0.5,1.5"));
  const HexTopology& t = mesh.topology();
  for (EdgeHandle e : t.edges())
    if (mesh.centroid(e) == Vec3(1.5, 0, 0)) return {mesh, e};  // its sheet is the x-edges of 1 < x < 2
  ADD_FAILURE() << "no edge at (1.5, 0, 0)";
  return {mesh, EdgeHandle()};
}

/// A mesh with a sheet that crosses itself three times in some hexes (all 12 of their edges are the
/// sheet's), and an edge of that sheet: a jittered 3x2x2 box after six operations that a random search of
/// scripts found and shortened (pillows, a face shrink, two dicings and a patch open-collapse; the ids are
/// those of the box as built). Callers check that the crossing is there.
inline std::pair<HexMesh, EdgeHandle> triply_crossing_sheet() {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.1, .seed = 377});
  for (const char* line : {"ap quad:34", "pillow-boundary hex:13 hex:0", "fs quad:80", "dice-sheet edge:133 2 curved",
                           "dice-sheet edge:215 2 curved", "oc-patch quad:355 quad:328 / quad:349 quad:343"})
    (void)apply_operation(mesh, parse_operation(line));
  const HexTopology& t = mesh.topology();
  const HexDual dual = HexDual::build(t);
  for (HexHandle h : t.hexes()) {
    std::map<std::uint32_t, std::set<std::uint32_t>> edges_by_sheet;
    for (QuadHandle q : t.hex_quads(h))
      for (EdgeHandle e : t.quad_edges(q)) edges_by_sheet[dual.sheet_of(e).index()].insert(e.index());
    for (const auto& [sheet, edges] : edges_by_sheet)
      if (edges.size() == 12) return {mesh, EdgeHandle(*edges.begin())};
  }
  ADD_FAILURE() << "no hex has all 12 edges in one sheet";
  return {mesh, EdgeHandle()};
}

/// A ring of `n` hexes whose square cross-section turns half a turn on the way round: section n is
/// section 0 with its corners (a, b) at (1 - a, 1 - b). The mesh is orientable, but the sheet of the
/// a-edges (the surface a = 1/2 around the ring) is a Moebius band: one-sided.
inline HexMesh half_twisted_ring(int n) {
  HexMeshSource source;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double around = 2 * pi * i / n;
    const double turn = pi * i / n;
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) {
        const double u = a - 0.5;
        const double w = b - 0.5;
        const double radial = 4.0 + std::cos(turn) * u - std::sin(turn) * w;
        const double up = std::sin(turn) * u + std::cos(turn) * w;
        source.points.emplace_back(radial * std::cos(around), radial * std::sin(around), up);
      }
  }
  const auto point = [&](int section, int a, int b) {
    if (section == n) return static_cast<std::uint32_t>(4 * 0 + (1 - a) + 2 * (1 - b));
    return static_cast<std::uint32_t>(4 * section + a + 2 * b);
  };
  for (int i = 0; i < n; ++i)
    source.hexes.push_back({point(i, 0, 0), point(i, 1, 0), point(i + 1, 1, 0), point(i + 1, 0, 0),
                            point(i, 0, 1), point(i, 1, 1), point(i + 1, 1, 1), point(i + 1, 0, 1)});
  return build_hex_mesh(source).mesh;
}

/// One hex built by hand whose y- face uses a second edge between corners 0 and 1, and the hex's edge
/// between them: the kernel holds it, but the faces' pieces could not meet, so cutting it is refused.
inline std::pair<HexMesh, EdgeHandle> hex_with_two_edges_on_one_side() {
  HexMesh mesh;
  std::array<VertexHandle, 8> v;
  for (int c = 0; c < 8; ++c) v[c] = mesh.add_vertex(Vec3(c == 1 || c == 2 || c == 5 || c == 6, c == 2 || c == 3 || c == 6 || c == 7, c >= 4));
  std::array<EdgeHandle, 12> edge;
  for (int i = 0; i < 12; ++i) edge[i] = mesh.add_edge(v[reference_hex::edge_corners[i][0]], v[reference_hex::edge_corners[i][1]]);
  const EdgeHandle second = mesh.add_edge(v[0], v[1]);
  const auto side = [&](VertexHandle a, VertexHandle b, bool y_face) {
    if (y_face && ((a == v[0] && b == v[1]) || (a == v[1] && b == v[0]))) return second;
    for (EdgeHandle e : edge) {
      const auto ends = mesh.topology().edge_vertices(e);
      if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) return e;
    }
    return EdgeHandle();
  };
  std::array<QuadHandle, 6> faces;
  for (int f = 0; f < 6; ++f) {
    std::array<VertexHandle, 4> cycle;
    std::array<EdgeHandle, 4> sides;
    for (int i = 0; i < 4; ++i) cycle[i] = v[reference_hex::face_corners[f][i]];
    for (int i = 0; i < 4; ++i) sides[i] = side(cycle[i], cycle[(i + 1) % 4], f == 2);
    faces[f] = mesh.add_quad(cycle, sides);
  }
  (void)mesh.add_hex(v, faces);
  return {mesh, edge[0]};
}

// A ring of n hexes around, between the cylinders r = radii[0], radii[1], ... (a layer of hexes between
// each two), from z = 0 to z = 0.5: every vertex on the exact surfaces, whose rims are creases (90 degrees)
// and whose cylinders are smooth (the quads' normals 360/n degrees apart).
inline HexMesh annulus(int n, const std::vector<double>& radii = {1.0, 1.5}) {
  HexMeshSource source;
  const int rings = static_cast<int>(radii.size());
  for (int z = 0; z < 2; ++z)
    for (int r = 0; r < rings; ++r)
      for (int i = 0; i < n; ++i) {
        const double angle = 2 * std::numbers::pi * i / n;
        source.points.emplace_back(radii[r] * std::cos(angle), radii[r] * std::sin(angle), 0.5 * z);
      }
  const auto point = [n, rings](int i, int r, int z) { return static_cast<std::uint32_t>(i % n + n * (r + rings * z)); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int i = 0; i < n; ++i)
      source.hexes.push_back({point(i, r, 0), point(i, r + 1, 0), point(i + 1, r + 1, 0), point(i + 1, r, 0),
                              point(i, r, 1), point(i, r + 1, 1), point(i + 1, r + 1, 1), point(i + 1, r, 1)});
  return build_hex_mesh(source).mesh;
}

// The largest distance from its cylinder of a boundary vertex within 0.1 of the inner (r = 1) or outer
// (r = 1.5) cylinder: those on the cylinders' quads and on the rims.
inline double off_the_cylinders(const HexMesh& mesh) {
  double worst = 0.0;
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : t.boundary_quads())
    for (VertexHandle v : t.quad_vertices(q)) {
      const Vec3 p = mesh.position(v);
      const double off = std::min(std::abs(std::hypot(p.x(), p.y()) - 1.0), std::abs(std::hypot(p.x(), p.y()) - 1.5));
      if (off < 0.1) worst = std::max(worst, off);
    }
  return worst;
}

}  // namespace hexdual::test
