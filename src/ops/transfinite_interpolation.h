// Transfinite (Coons) interpolation of the points around a quad's or hex's grid of pieces: where refinement
// and dicing put the new vertices inside a quad or hex, given those on its sides (or faces). It equals the
// bilinear (trilinear) image of the corners where the sides are straight and evenly divided, and follows
// the sides where they are curved.
#pragma once

#include <array>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// The point (s, t) of a grid of na x nb pieces, at fractions (a, b) of the way across, from the points on
/// the grid's sides: x(i, j) for i in {0, na} or j in {0, nb}.
template <class At>
[[nodiscard]] Vec3 coons_point(const At& x, int na, int nb, int s, int t, double a, double b) {
  const Vec3 sides = (1 - b) * x(s, 0) + b * x(s, nb) + (1 - a) * x(0, t) + a * x(na, t);
  const Vec3 corners = (1 - a) * (1 - b) * x(0, 0) + a * (1 - b) * x(na, 0) + a * b * x(na, nb) + (1 - a) * b * x(0, nb);
  return sides - corners;
}

/// The point p of a grid of n[0] x n[1] x n[2] pieces, at fractions u of the way across each axis, from the
/// points on the grid's faces: x(i, j, l) with some coordinate 0 or n[axis]. Faces, less edges, plus corners.
template <class At>
[[nodiscard]] Vec3 transfinite_point(const At& x, const std::array<int, 3>& n, const std::array<int, 3>& p,
                                     const std::array<double, 3>& u) {
  const auto w = [&](int axis, int end) { return end == 0 ? 1.0 - u[axis] : u[axis]; };
  const int i = p[0], j = p[1], l = p[2];
  Vec3 on_faces = Vec3::Zero(), on_edges = Vec3::Zero(), at_corners = Vec3::Zero();
  for (int e = 0; e < 2; ++e) {
    on_faces += w(0, e) * x(e * n[0], j, l) + w(1, e) * x(i, e * n[1], l) + w(2, e) * x(i, j, e * n[2]);
    for (int f = 0; f < 2; ++f) {
      on_edges += w(0, e) * w(1, f) * x(e * n[0], f * n[1], l) + w(0, e) * w(2, f) * x(e * n[0], j, f * n[2]) +
                  w(1, e) * w(2, f) * x(i, e * n[1], f * n[2]);
      for (int g = 0; g < 2; ++g) at_corners += w(0, e) * w(1, f) * w(2, g) * x(e * n[0], f * n[1], g * n[2]);
    }
  }
  return on_faces - on_edges + at_corners;
}

}  // namespace hexdual
