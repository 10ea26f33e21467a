// RegionProblem: a SmoothingRegion seen as an optimisation problem (private to the smoothers).
//
// The region's vertices become local points; the free and sliding ones also become variables: a free
// point moves as base + L * (x0, x1, x2), a sliding one as base + L * (x0 d0 + x1 d1) along its allowed
// directions, with L the region's mean edge length so that variables and energies are dimensionless.
// Each hex has 9 frames: its 8 corners (the corner's three edge vectors, as for corner Jacobians) and its
// centre (the principal axes), those of hex_jacobian.h. A frame is active when some move of the movable
// points changes its determinant; the others are left out of energies and minima. Besides frames whose 4
// points are all fixed, a corner frame cannot change when its 4 points lie in a plane that every movable
// one among them slides in, or when the corner and two of its neighbours are fixed on one line (its
// determinant is then 0 whatever the third does): the flat corners an operation leaves against a fixed
// planar boundary. A hex with such a frame at det <= 0 is stuck: no move makes it valid.
#pragma once

#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <LBFGS.h>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "hexdual/geometry/region.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual::smoothing_detail {

using Mat3 = Eigen::Matrix3d;
using Vector = Eigen::VectorXd;

inline constexpr int frames_per_hex = 9;  ///< 8 corners, then the centre
inline constexpr int centre_frame = 8;

/// The three columns of frame `frame` (0..7 a corner, 8 the centre) of a hex with corners p.
/// add_frame_gradient adds to gp the gradient with respect to the 8 corners of a function of the frame's
/// columns whose gradient with respect to the columns is g (column k: d/d column k).
inline Mat3 frame_columns(const std::array<Vec3, 8>& p, int frame) {
  Mat3 e;
  if (frame < 8) {
    const auto& n = reference_hex::corner_neighbours[frame];
    for (int k = 0; k < 3; ++k) e.col(k) = p[n[k]] - p[frame];
    return e;
  }
  // Principal axes: (sum over face 2k+1 - sum over face 2k) / 4, as hex_jacobian.h computes them.
  for (int k = 0; k < 3; ++k) {
    Vec3 axis = Vec3::Zero();
    for (int c : reference_hex::face_corners[2 * k + 1]) axis += p[c];
    for (int c : reference_hex::face_corners[2 * k]) axis -= p[c];
    e.col(k) = axis / 4.0;
  }
  return e;
}

inline void add_frame_gradient(int frame, const Mat3& g, std::array<Vec3, 8>& gp) {
  if (frame < 8) {
    const auto& n = reference_hex::corner_neighbours[frame];
    for (int k = 0; k < 3; ++k) {
      gp[n[k]] += g.col(k);
      gp[frame] -= g.col(k);
    }
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3 quarter = g.col(k) / 4.0;
    for (int c : reference_hex::face_corners[2 * k + 1]) gp[c] += quarter;
    for (int c : reference_hex::face_corners[2 * k]) gp[c] -= quarter;
  }
}


class RegionProblem {
 public:
  struct Hex {
    std::array<std::uint32_t, 8> point;  ///< local point of each corner
    std::uint16_t active = 0;            ///< bit f: frame f is active
    bool stuck = false;                  ///< some inactive frame has det <= 0
    double inverse_size = 1.0;           ///< 1 / (the hex's mean edge length in the input)
    HexHandle handle;
  };

  /// The region's problem with the mesh's positions, or with position(v) for every vertex v instead.
  RegionProblem(const HexMesh& mesh, const SmoothingRegion& region,
                const std::function<Vec3(VertexHandle)>& position = {});

  [[nodiscard]] int num_variables() const { return num_variables_; }
  [[nodiscard]] double length_scale() const { return length_; }
  [[nodiscard]] const std::vector<Hex>& hexes() const { return hexes_; }
  [[nodiscard]] std::size_t num_active_frames() const { return num_active_frames_; }
  [[nodiscard]] std::size_t num_points() const { return vertex_.size(); }
  [[nodiscard]] VertexHandle vertex(std::size_t point) const { return vertex_[point]; }
  [[nodiscard]] bool movable(std::size_t point) const { return dofs_[point] > 0; }
  /// Hexes that no move of the movable points can make valid (see above).
  [[nodiscard]] std::size_t num_stuck_hexes() const { return num_stuck_hexes_; }

  /// The position of every local point for variables x (x = 0 is the input).
  void positions(const Vector& x, std::vector<Vec3>& out) const;
  /// Turns a gradient with respect to the points into one with respect to the variables.
  void pull_back(const std::vector<Vec3>& point_gradient, Vector& g) const;
  /// Moves the region's movable vertices of `mesh` to the positions for x.
  void write(HexMesh& mesh, const Vector& x) const;

  [[nodiscard]] std::array<Vec3, 8> corners(const std::vector<Vec3>& points, const Hex& hex) const {
    std::array<Vec3, 8> p;
    for (int c = 0; c < 8; ++c) p[c] = points[hex.point[c]];
    return p;
  }

  /// Sum over the active frames of energy(frame columns, hex) with its gradient: energy returns the value
  /// and writes d/d columns into its third argument. Returns +infinity as soon as a term is not finite.
  template <class Energy>
  double evaluate(const Vector& x, Vector& g, Energy&& energy) const {
    positions(x, points_);
    point_gradient_.assign(points_.size(), Vec3::Zero());
    double total = 0.0;
    for (const Hex& hex : hexes_) {
      const std::array<Vec3, 8> p = corners(points_, hex);
      std::array<Vec3, 8> gp;
      gp.fill(Vec3::Zero());
      for (int f = 0; f < frames_per_hex; ++f) {
        if (!((hex.active >> f) & 1U)) continue;
        Mat3 gf;
        const double value = energy(frame_columns(p, f), hex, gf);
        if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
        total += value;
        add_frame_gradient(f, gf, gp);
      }
      for (int c = 0; c < 8; ++c) point_gradient_[hex.point[c]] += gp[c];
    }
    pull_back(point_gradient_, g);
    if (!g.allFinite()) return std::numeric_limits<double>::infinity();
    return total;
  }

  /// The smallest value of measure(frame columns, hex) over the active frames (+infinity when none).
  template <class Measure>
  double min_over_frames(const Vector& x, Measure&& measure) const {
    positions(x, points_);
    double smallest = std::numeric_limits<double>::infinity();
    for (const Hex& hex : hexes_) {
      const std::array<Vec3, 8> p = corners(points_, hex);
      for (int f = 0; f < frames_per_hex; ++f)
        if ((hex.active >> f) & 1U) smallest = std::min(smallest, measure(frame_columns(p, f), hex));
    }
    return smallest;
  }

 private:
  std::vector<Hex> hexes_;
  std::vector<VertexHandle> vertex_;      // per local point
  std::vector<Vec3> base_;                // per local point: its input position
  std::vector<std::int32_t> first_var_;   // per local point: its first variable, or -1 when fixed
  std::vector<std::uint8_t> dofs_;        // per local point: 0, 1, 2 or 3 variables
  std::vector<std::array<Vec3, 2>> directions_;  // per local point: sliding directions (dofs 1 or 2)
  int num_variables_ = 0;
  double length_ = 1.0;
  std::size_t num_active_frames_ = 0;
  std::size_t num_stuck_hexes_ = 0;
  [[nodiscard]] bool corner_frame_can_change(const Hex& hex, int corner) const;
  mutable std::vector<Vec3> points_;          // scratch
  mutable std::vector<Vec3> point_gradient_;  // scratch
};

/// Runs L-BFGS on f from x, keeping the best finite point it evaluated: the line search of LBFGS++ throws
/// when it cannot make progress, and then that point is the answer. Returns the number of evaluations.
template <class Function>
int minimise(Function&& f, Vector& x, const LBFGSpp::LBFGSParam<double>& param) {
  Vector best = x;
  double best_value = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  auto tracked = [&](const Vector& at, Vector& g) {
    ++evaluations;
    double value = f(at, g);
    if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
    if (value < best_value) {
      best_value = value;
      best = at;
    }
    return value;
  };
  Vector g(x.size());
  if (!std::isfinite(tracked(x, g)) || x.size() == 0) return evaluations;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);  // a bad parameter throws here
  try {
    double value = 0.0;
    Vector start = x;
    solver.minimize(tracked, start, value);
  } catch (const std::logic_error&) {
    // The line search gave up (no decrease along the direction, or too small a step): keep the best point.
  } catch (const std::runtime_error&) {
    // It ran out of line-search steps: the same. Anything else (bad_alloc) is no reason to stop quietly.
  }
  x = best;
  return evaluations;
}

/// The L-BFGS settings both smoothers start from.
LBFGSpp::LBFGSParam<double> lbfgs_settings(int max_iterations, double gradient_tolerance);

}  // namespace hexdual::smoothing_detail
