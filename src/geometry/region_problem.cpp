#include "region_problem.h"

#include <algorithm>
#include <unordered_map>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual::smoothing_detail {

RegionProblem::RegionProblem(const HexMesh& mesh, const SmoothingRegion& region,
                             const std::function<Vec3(VertexHandle)>& position_of) {
  auto position = [&](VertexHandle v) { return position_of ? position_of(v) : mesh.position(v); };
  const HexTopology& topology = mesh.topology();
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  auto point_of = [&](VertexHandle v) {
    auto [it, inserted] = local.try_emplace(v.index(), static_cast<std::uint32_t>(vertex_.size()));
    if (inserted) {
      vertex_.push_back(v);
      base_.push_back(position(v));
      first_var_.push_back(-1);
      dofs_.push_back(0);
      directions_.push_back({Vec3::Zero(), Vec3::Zero()});
    }
    return it->second;
  };
  double edge_sum = 0.0;
  std::size_t edge_count = 0;
  hexes_.reserve(region.hexes.size());
  for (HexHandle h : region.hexes) {
    if (!topology.is_alive(h)) continue;
    Hex hex;
    hex.handle = h;
    const auto corners = topology.hex_vertices(h);
    for (int c = 0; c < 8; ++c) hex.point[c] = point_of(corners[c]);
    double sum = 0.0;
    for (const auto& edge : reference_hex::edge_corners)
      sum += (position(corners[edge[0]]) - position(corners[edge[1]])).norm();
    edge_sum += sum;
    edge_count += 12;
    const double mean = sum / 12.0;
    hex.inverse_size = mean > 0.0 && std::isfinite(mean) ? 1.0 / mean : 1.0;
    hexes_.push_back(hex);
  }
  length_ = edge_count > 0 && edge_sum > 0.0 && std::isfinite(edge_sum) ? edge_sum / static_cast<double>(edge_count) : 1.0;
  // A region vertex that belongs to no region hex would move nothing; only points of region hexes count.
  for (VertexHandle v : region.free_vertices) {
    const auto it = local.find(v.index());
    if (it == local.end()) continue;
    first_var_[it->second] = num_variables_;
    dofs_[it->second] = 3;
    num_variables_ += 3;
  }
  for (const SlidingVertex& s : region.sliding_vertices) {
    const auto it = local.find(s.vertex.index());
    if (it == local.end() || s.directions.empty() || s.directions.size() > 2) continue;
    first_var_[it->second] = num_variables_;
    dofs_[it->second] = static_cast<std::uint8_t>(s.directions.size());
    for (std::size_t d = 0; d < s.directions.size(); ++d) directions_[it->second][d] = s.directions[d];
    num_variables_ += static_cast<int>(s.directions.size());
  }
  for (Hex& hex : hexes_) {
    const std::array<Vec3, 8> p = corners(base_, hex);
    bool movable = false;
    for (int c = 0; c < 8; ++c) {
      if (corner_frame_can_change(hex, c))
        hex.active |= static_cast<std::uint16_t>(1U << c);
      else
        hex.stuck |= !(frame_columns(p, c).determinant() > 0.0);
      movable |= dofs_[hex.point[c]] > 0;
    }
    if (movable)
      hex.active |= static_cast<std::uint16_t>(1U << centre_frame);
    else
      hex.stuck |= !(frame_columns(p, centre_frame).determinant() > 0.0);
    for (int f = 0; f < frames_per_hex; ++f) num_active_frames_ += (hex.active >> f) & 1U;
    num_stuck_hexes_ += hex.stuck;
  }
}

bool RegionProblem::corner_frame_can_change(const Hex& hex, int corner) const {
  const auto& n = reference_hex::corner_neighbours[corner];
  const std::array<std::uint32_t, 4> points{hex.point[corner], hex.point[n[0]], hex.point[n[1]], hex.point[n[2]]};
  if (std::ranges::none_of(points, [&](std::uint32_t i) { return dofs_[i] > 0; })) return false;
  const Mat3 e = frame_columns(corners(base_, hex), corner);
  const double longest = std::max({e.col(0).norm(), e.col(1).norm(), e.col(2).norm()});
  if (!(longest > 0.0)) return true;
  constexpr double tolerance = 1e-9;
  // The corner and two neighbours fixed on one line: det = (a x b) . c = 0 for every c.
  if (dofs_[points[0]] == 0)
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (dofs_[points[1 + i]] == 0 && dofs_[points[1 + j]] == 0 &&
            e.col(i).cross(e.col(j)).norm() <= tolerance * e.col(i).norm() * e.col(j).norm())
          return false;
  // All 4 points in a plane that every movable one slides in.
  Vec3 normal = e.col(0).cross(e.col(1));
  for (const Vec3& candidate : {Vec3(e.col(1).cross(e.col(2))), Vec3(e.col(2).cross(e.col(0)))})
    if (candidate.norm() > normal.norm()) normal = candidate;
  if (!(normal.norm() > tolerance * longest * longest)) return true;
  normal.normalize();
  if (std::abs(e.determinant()) > tolerance * longest * longest * longest) return true;
  for (std::uint32_t i : points) {
    if (dofs_[i] == 3) return true;
    for (int d = 0; d < dofs_[i]; ++d)
      if (std::abs(directions_[i][d].dot(normal)) > tolerance) return true;
  }
  return false;
}

void RegionProblem::positions(const Vector& x, std::vector<Vec3>& out) const {
  out = base_;
  for (std::size_t i = 0; i < base_.size(); ++i) {
    const int first = first_var_[i];
    switch (dofs_[i]) {
      case 3:
        out[i] += length_ * Vec3(x[first], x[first + 1], x[first + 2]);
        break;
      case 2:
        out[i] += length_ * (x[first] * directions_[i][0] + x[first + 1] * directions_[i][1]);
        break;
      case 1:
        out[i] += length_ * x[first] * directions_[i][0];
        break;
      default:
        break;
    }
  }
}

void RegionProblem::pull_back(const std::vector<Vec3>& point_gradient, Vector& g) const {
  g.setZero(num_variables_);
  for (std::size_t i = 0; i < base_.size(); ++i) {
    const int first = first_var_[i];
    const Vec3 gi = length_ * point_gradient[i];
    switch (dofs_[i]) {
      case 3:
        g.segment<3>(first) = gi;
        break;
      case 2:
        g[first] = gi.dot(directions_[i][0]);
        g[first + 1] = gi.dot(directions_[i][1]);
        break;
      case 1:
        g[first] = gi.dot(directions_[i][0]);
        break;
      default:
        break;
    }
  }
}

void RegionProblem::write(HexMesh& mesh, const Vector& x) const {
  std::vector<Vec3> p;
  positions(x, p);
  // All-or-nothing: room in an attached log for every write before the first (the writes then cannot throw).
  if (EditLog* log = mesh.edit_log()) log->make_room_for(base_.size());
  for (std::size_t i = 0; i < base_.size(); ++i)
    if (dofs_[i] > 0) mesh.set_position(vertex_[i], p[i]);
}

LBFGSpp::LBFGSParam<double> lbfgs_settings(int max_iterations, double gradient_tolerance) {
  LBFGSpp::LBFGSParam<double> param;
  param.m = 8;
  param.epsilon = gradient_tolerance;
  param.epsilon_rel = 0.0;
  param.past = 3;
  param.delta = 1e-7;
  param.max_iterations = max_iterations;
  param.max_linesearch = 30;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_ARMIJO;  // the Wolfe test often fails next to a barrier
  return param;
}

}  // namespace hexdual::smoothing_detail
