// Small meshes for the dual tests, built in the test (header-only): grids, the atomic pillow state, and
// twisted rings of hexes whose sheets are Moebius bands or cross themselves.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>
#include <utility>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual::test {

inline HexMesh grid(int nx, int ny, int nz) {
  GridOptions options;
  options.nx = nx;
  options.ny = ny;
  options.nz = nz;
  return make_grid(options);
}

/// The atomic pillow on the top face of a unit cube, built entity by entity (operations.md, AP): the cube,
/// P1 on Q1 (the cube's top face), P2 on Q2 (a second quad on the same vertices and edges, on the boundary).
struct PillowMesh {
  HexMesh mesh;
  HexHandle cube, p1, p2;
  QuadHandle q1, q2;
  std::array<EdgeHandle, 4> up;  // the pillow sheet's edges 4-8, 5-9, 6-10, 7-11
};

inline PillowMesh pillow_mesh() {
  PillowMesh s;
  HexMesh& m = s.mesh;
  std::array<VertexHandle, 12> v;
  const std::array<Vec3, 12> p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                               Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1),
                               Vec3(0.25, 0.25, 1.5), Vec3(0.75, 0.25, 1.5), Vec3(0.75, 0.75, 1.5), Vec3(0.25, 0.75, 1.5)};
  for (int i = 0; i < 12; ++i) v[i] = m.add_vertex(p[i]);
  const auto edge = [&](int a, int b) { return m.add_edge(v[a], v[b]); };
  std::array<EdgeHandle, 12> ce;
  for (int i = 0; i < 12; ++i) ce[i] = edge(reference_hex::edge_corners[i][0], reference_hex::edge_corners[i][1]);
  const auto quad = [&](std::array<int, 4> c, std::array<EdgeHandle, 4> e) {
    return m.add_quad({v[c[0]], v[c[1]], v[c[2]], v[c[3]]}, e);
  };
  std::array<QuadHandle, 6> cq;
  cq[0] = quad({0, 4, 7, 3}, {ce[8], ce[7], ce[11], ce[3]});
  cq[1] = quad({1, 2, 6, 5}, {ce[1], ce[10], ce[5], ce[9]});
  cq[2] = quad({0, 1, 5, 4}, {ce[0], ce[9], ce[4], ce[8]});
  cq[3] = quad({3, 7, 6, 2}, {ce[11], ce[6], ce[10], ce[2]});
  cq[4] = quad({0, 3, 2, 1}, {ce[3], ce[2], ce[1], ce[0]});
  cq[5] = quad({4, 5, 6, 7}, {ce[4], ce[5], ce[6], ce[7]});
  s.q1 = cq[5];
  s.cube = m.add_hex({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]}, cq);
  s.q2 = quad({4, 5, 6, 7}, {ce[4], ce[5], ce[6], ce[7]});
  s.up = {edge(4, 8), edge(5, 9), edge(6, 10), edge(7, 11)};
  const std::array<EdgeHandle, 4> inner{edge(8, 9), edge(9, 10), edge(10, 11), edge(11, 8)};
  const QuadHandle top = quad({8, 9, 10, 11}, inner);
  const QuadHandle x0 = quad({4, 8, 11, 7}, {s.up[0], inner[3], s.up[3], ce[7]});
  const QuadHandle x1 = quad({5, 6, 10, 9}, {ce[5], s.up[2], inner[1], s.up[1]});
  const QuadHandle y0 = quad({4, 5, 9, 8}, {ce[4], s.up[1], inner[0], s.up[0]});
  const QuadHandle y1 = quad({7, 11, 10, 6}, {s.up[3], inner[2], s.up[2], ce[6]});
  const std::array<VertexHandle, 8> corners{v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]};
  s.p1 = m.add_hex(corners, {x0, x1, y0, y1, s.q1, top});
  s.p2 = m.add_hex(corners, {x0, x1, y0, y1, s.q2, top});
  return s;
}

/// A ring of `segments` stations of nu x nw hexes around the z axis, its last station glued to its first
/// after `quarter_turns` quarter turns of the cross-section about the ring's axis (1 needs nu == nw).
/// Cross-section point (i, j) sits at radial offset i - nu/2 and height j - nw/2; the ring has
/// segments * nu * nw hexes.
inline HexMesh twisted_ring(int segments, int nu, int nw, int quarter_turns) {
  HexMeshSource source;
  const double radius = 3.0 * (nu + nw);
  for (int s = 0; s < segments; ++s) {
    const double phi = 2.0 * std::numbers::pi * s / segments;
    const double theta = quarter_turns * 0.5 * std::numbers::pi * s / segments;
    for (int j = 0; j <= nw; ++j)
      for (int i = 0; i <= nu; ++i) {
        const double x = i - nu / 2.0;
        const double y = j - nw / 2.0;
        const double r = radius + std::cos(theta) * x - std::sin(theta) * y;
        const double z = std::sin(theta) * x + std::cos(theta) * y;
        source.points.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
      }
  }
  const auto id = [&](int s, int i, int j) -> std::uint32_t {
    if (s == segments) {
      s = 0;
      const int turns = ((quarter_turns % 4) + 4) % 4;
      if (turns == 1) std::tie(i, j) = std::pair(nw - j, i);  // (x, y) -> (-y, x)
      if (turns == 2) std::tie(i, j) = std::pair(nu - i, nw - j);
      if (turns == 3) std::tie(i, j) = std::pair(j, nu - i);
    }
    return static_cast<std::uint32_t>((s * (nw + 1) + j) * (nu + 1) + i);
  };
  for (int s = 0; s < segments; ++s)
    for (int j = 0; j < nw; ++j)
      for (int i = 0; i < nu; ++i)
        source.hexes.push_back({id(s, i, j), id(s, i + 1, j), id(s, i + 1, j + 1), id(s, i, j + 1),
                                id(s + 1, i, j), id(s + 1, i + 1, j), id(s + 1, i + 1, j + 1), id(s + 1, i, j + 1)});
  return build_hex_mesh(source).mesh;
}

}  // namespace hexdual::test
