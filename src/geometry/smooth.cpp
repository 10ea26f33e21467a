#include "hexdual/geometry/smooth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "hexdual/geometry/hex_quality.h"
#include "hexdual/mesh/edit_log.h"
#include "boundary_surface.h"
#include "smoothing_steps.h"

namespace hexdual {

namespace {

using smoothing_detail::Mat3;
using smoothing_detail::RegionProblem;
using smoothing_detail::Vector;

void tally(RegionQuality& quality, const std::array<Vec3, 8>& corners) {
  const ScaledJacobian sj = scaled_jacobian(corners);
  ++quality.num_hexes;
  if (sj.degenerate || sj.value <= 0.0) ++quality.num_invalid;
  quality.min_scaled_jacobian = std::min(quality.min_scaled_jacobian, sj.degenerate ? 0.0 : sj.value);
  if (sj.degenerate || sj.value <= 0.0) return;  // counted as invalid; its stretch says nothing more
  quality.min_valid_scaled_jacobian = std::min(quality.min_valid_scaled_jacobian, sj.value);
  const QualityValue ratio = hex_measure(HexMeasure::edge_ratio, corners);
  quality.max_edge_ratio =
      std::max(quality.max_edge_ratio, ratio.degenerate ? std::numeric_limits<double>::infinity() : ratio.value);
}

RegionQuality quality_of(const RegionProblem& problem, const std::vector<Vec3>& points) {
  RegionQuality quality;
  for (const RegionProblem::Hex& hex : problem.hexes()) tally(quality, problem.corners(points, hex));
  return quality;
}

// How much of the worst scaled Jacobian putting sliding vertices back on the surface may cost: it moves
// them by about d^2 / (2R), and a surface that is really there is worth a little quality.
constexpr double projection_slack = 0.02;

bool better(const RegionQuality& a, const RegionQuality& b) {
  return a.num_invalid < b.num_invalid ||
         (a.num_invalid == b.num_invalid && a.min_scaled_jacobian > b.min_scaled_jacobian);
}

// Worse: more invalid hexes, a lower worst scaled Jacobian, or an edge all but collapsed in a result that is
// still not valid. The scaled Jacobian is blind to size, so the untangler can trade an inverted corner for
// an edge 10^4 times shorter than its neighbours; a worst edge ratio (of the valid hexes) grown past
// stretch_limit times the input's is then refused. Thin hexes next to a flat one that the fixed boundary pins (edge ratio 2 -> 50 on a grid) pass.
// Stretched past the limit without becoming valid: a valid result is worth a thin hex (validity is what
// analysis needs first), an invalid one is not worth a collapsed edge.
bool stretched(const RegionQuality& result, const RegionQuality& input) {
  constexpr double stretch_limit = 100.0;
  return result.num_invalid > 0 && result.max_edge_ratio > stretch_limit * std::max(input.max_edge_ratio, 1.0);
}

// With as many invalid hexes and no higher minimum, nothing was gained: then the valid hexes must not have
// become worse either (a stuck hex, or one inside out, would otherwise let them fall for nothing).
bool worse_in_some_respect(const RegionQuality& result, const RegionQuality& input) {
  constexpr double no_gain = 1e-9;
  const bool gained = result.num_invalid < input.num_invalid ||
                      result.min_scaled_jacobian > input.min_scaled_jacobian + no_gain;
  return result.num_invalid > input.num_invalid || result.min_scaled_jacobian < input.min_scaled_jacobian ||
         stretched(result, input) ||
         (!gained && result.min_valid_scaled_jacobian < input.min_valid_scaled_jacobian);
}

bool all_finite(const std::vector<Vec3>& points) {
  return std::ranges::all_of(points, [](const Vec3& p) { return p.allFinite(); });
}

// The part of the region step 2 works on: the movable vertices of the hexes whose scaled Jacobian (at
// `points`) is within weak_margin of the worst, and every region hex at one of these vertices. Raising the
// worst hexes rarely needs to move vertices further away (on the grid targets it did as well as the whole
// region), and the smaller problem makes the barrier rounds several times faster.
SmoothingRegion weak_part(const RegionProblem& problem, const SmoothingRegion& region, const std::vector<Vec3>& points,
                          double weak_margin) {
  const auto& hexes = problem.hexes();
  std::vector<double> quality(hexes.size());
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hexes.size(); ++i) {
    const ScaledJacobian sj = scaled_jacobian(problem.corners(points, hexes[i]));
    quality[i] = sj.degenerate ? -1.0 : sj.value;
    worst = std::min(worst, quality[i]);
  }
  std::vector<std::vector<std::uint32_t>> hexes_at_point(problem.num_points());
  for (std::size_t i = 0; i < hexes.size(); ++i)
    for (std::uint32_t p : hexes[i].point) hexes_at_point[p].push_back(static_cast<std::uint32_t>(i));
  std::unordered_set<std::uint32_t> moving;  // vertex indices
  std::unordered_set<std::uint32_t> touched;  // local hex indices
  for (std::size_t i = 0; i < hexes.size(); ++i) {
    if (!(quality[i] < worst + weak_margin)) continue;
    for (std::uint32_t p : hexes[i].point)
      if (problem.movable(p) && moving.insert(problem.vertex(p).index()).second)
        for (std::uint32_t j : hexes_at_point[p]) touched.insert(j);
  }
  SmoothingRegion part;
  for (std::uint32_t j : touched) part.hexes.push_back(hexes[j].handle);
  std::ranges::sort(part.hexes);
  for (VertexHandle v : region.free_vertices)
    if (moving.contains(v.index())) part.free_vertices.push_back(v);
  for (const SlidingVertex& s : region.sliding_vertices)
    if (moving.contains(s.vertex.index())) part.sliding_vertices.push_back(s);
  return part;
}

// The scaled Jacobian of a hex of the problem at `points` (0 for a degenerate one).
double hex_scaled_jacobian(const RegionProblem& problem, const std::vector<Vec3>& points, std::uint32_t h) {
  const ScaledJacobian sj = scaled_jacobian(problem.corners(points, problem.hexes()[h]));
  return sj.degenerate ? 0.0 : sj.value;
}

// Puts the sliding vertices of `points` (the smoothed result) back onto the boundary surface they slid off
// (boundary_surface.h), one at a time: the whole way or, if that makes a hex at the vertex invalid or takes
// it more than projection_slack below its scaled Jacobian before any was put back, half way; else it stays.
// So no hex loses more than the slack over all its corners. A surface point farther than half the vertex's
// move is no correction of that move (another part of the boundary) and is not taken; distances within
// rounding of 0 are none. If the whole result is then worse than the input (`before`), nothing is put back.
void project_sliding_vertices(const HexMesh& mesh, const RegionProblem& problem, const SmoothingRegion& region,
                              const smoothing_detail::BoundarySurface& surface,
                              const std::unordered_map<std::uint32_t, std::size_t>& point_of,
                              std::vector<Vec3>& points, RegionQuality& quality, SmoothResult& result) {
  const std::size_t num_hexes = problem.hexes().size();
  std::vector<std::vector<std::uint32_t>> hexes_at(problem.num_points());
  std::vector<double> sj_before(num_hexes);
  for (std::uint32_t h = 0; h < num_hexes; ++h) {
    for (std::uint32_t p : problem.hexes()[h].point) hexes_at[p].push_back(h);
    sj_before[h] = hex_scaled_jacobian(problem, points, h);
  }
  const double rounding = 1e-9 * problem.length_scale();
  std::vector<Vec3> projected = points;
  std::size_t num_projected = 0;
  double off_before = 0.0, off_after = 0.0;
  for (std::size_t i = 0; i < region.sliding_vertices.size(); ++i) {
    const VertexHandle v = region.sliding_vertices[i].vertex;
    const auto found = point_of.find(v.index());
    if (found == point_of.end()) continue;
    const std::size_t p = found->second;
    const Vec3 at = projected[p];
    const Vec3 offset = surface.project(i, at) - at;
    const double distance = offset.norm();
    if (!(distance > rounding) || !offset.allFinite()) continue;
    off_before = std::max(off_before, distance);
    double left = distance;
    if (distance <= 0.5 * (at - mesh.position(v)).norm()) {
      for (const double fraction : {1.0, 0.5}) {
        projected[p] = at + fraction * offset;
        const bool keeps_up = std::ranges::all_of(hexes_at[p], [&](std::uint32_t h) {
          const double sj = hex_scaled_jacobian(problem, projected, h);
          return (sj > 0.0 || sj_before[h] <= 0.0) && sj >= sj_before[h] - projection_slack;
        });
        if (keeps_up) {
          left = (1.0 - fraction) * distance;
          ++num_projected;
          break;
        }
        projected[p] = at;
      }
    }
    off_after = std::max(off_after, left);
  }
  result.max_off_surface = off_before;
  result.max_left_off_surface = off_after;
  if (num_projected == 0) return;
  const RegionQuality projected_quality = quality_of(problem, projected);
  if (worse_in_some_respect(projected_quality, result.before)) {
    result.max_left_off_surface = off_before;
    return;
  }
  points = std::move(projected);
  quality = projected_quality;
  result.num_projected = num_projected;
}

}  // namespace

RegionQuality region_quality(const HexMesh& mesh, std::span<const HexHandle> hexes) {
  RegionQuality quality;
  for (HexHandle h : hexes)
    if (mesh.topology().is_alive(h)) tally(quality, mesh.hex_corners(h));
  return quality;
}

namespace smoothing_detail {

MaxMinResult maximise_worst(const RegionProblem& problem, Vector& x, const MaxMinOptions& options) {
  MaxMinResult result;
  const double min_length = degenerate_length_ratio * problem.length_scale();
  auto min_sj = [&](const Vector& at) {
    return problem.min_over_frames(
        at, [&](const Mat3& e, const RegionProblem::Hex&) { return frame_scaled_jacobian(e, min_length); });
  };
  double m = min_sj(x);
  result.min_before = m;
  result.min_after = m;
  // A degenerate frame (-2) has no scaled Jacobian to raise; the barrier cannot start there.
  if (problem.num_variables() == 0 || problem.num_active_frames() == 0 || !(m > -1.5)) return result;
  double t = m - std::max(0.1, 0.5 * (1.0 - m));
  int stalled = 0;
  for (int round = 0; round < options.max_rounds && result.evaluations < options.max_evaluations; ++round) {
    const auto param =
        lbfgs_settings(std::min(options.max_iterations, options.max_evaluations - result.evaluations), 1e-6);
    auto barrier = [&](const Vector& at, Vector& grad) {
      return problem.evaluate(at, grad, [&](const Mat3& e, const RegionProblem::Hex& hex, Mat3& ge) {
        return barrier_energy(e, hex.inverse_size, t, min_length, options.eps, options.theta, options.shape_weight, ge);
      });
    };
    result.evaluations += minimise(barrier, x, param);
    ++result.rounds;
    const double m_new = min_sj(x);
    if (options.progress) options.progress(static_cast<double>(round + 1) / options.max_rounds);
    stalled = m_new < m + 1e-4 ? stalled + 1 : 0;
    m = std::max(m, m_new);
    if (stalled >= 2 || m - t < 1e-4) break;
    t += 0.7 * (m_new - t);
  }
  result.min_after = min_sj(x);
  return result;
}

}  // namespace smoothing_detail

namespace {

// What one pass of the two steps found, on the points of the problem it ran on.
struct Pass {
  std::vector<Vec3> points;
  RegionQuality quality;
  UntangleResult untangle;
  double max_min_before = 0.0;
  double max_min_after = 0.0;
  StepTwoStretch stretch = StepTwoStretch::within_limit;
  int evaluations = 0;
};

// The regularisation at which the foldover-free energy is a barrier at det J = 0.
constexpr double barrier_eps = 1e-10;

// What step 2 left: its report, the region's points and their quality.
struct Step2 {
  smoothing_detail::MaxMinResult result;
  std::vector<Vec3> points;
  RegionQuality quality;
  std::vector<double> edge_ratios;  ///< per hex of the problem
};

// Each hex's edge ratio (longest over shortest edge; infinite when an edge has no length) at `points`.
std::vector<double> edge_ratios(const RegionProblem& problem, const std::vector<Vec3>& points) {
  std::vector<double> ratios;
  ratios.reserve(problem.hexes().size());
  for (const RegionProblem::Hex& hex : problem.hexes()) {
    const QualityValue ratio = hex_measure(HexMeasure::edge_ratio, problem.corners(points, hex));
    ratios.push_back(ratio.degenerate ? std::numeric_limits<double>::infinity() : ratio.value);
  }
  return ratios;
}

// Step 2 raises quality; it must not buy it with size: no hex's edge ratio may grow past max_stretch times
// what it was after step 1 (per hex, so that a layer of thin hexes elsewhere hides nothing).
bool overstretched(const std::vector<double>& raised, const std::vector<double>& untangled, double max_stretch) {
  for (std::size_t i = 0; i < raised.size(); ++i)
    if (raised[i] > max_stretch * std::max(untangled[i], 1.0)) return true;
  return false;
}

// Steps 1 and 2 once, from the problem's positions (x = 0); progress goes to report(fraction of the pass).
Pass smoothing_pass(const HexMesh& mesh, const SmoothingRegion& region, const RegionProblem& problem,
                    const SmoothOptions& options, const std::function<void(double)>& report) {
  Pass pass;
  // Step 1 on the whole region.
  Vector x = Vector::Zero(problem.num_variables());
  UntangleOptions untangle_options = options.untangle;
  untangle_options.progress = [&report](double f) { report(0.5 * f); };
  pass.untangle = smoothing_detail::untangle(problem, x, untangle_options);
  pass.evaluations += pass.untangle.evaluations;
  problem.positions(x, pass.points);
  pass.quality = quality_of(problem, pass.points);

  // Step 2 on the part around the weakest hexes, from step 1's positions.
  if (options.maximise_worst && all_finite(pass.points)) {
    std::unordered_map<std::uint32_t, std::size_t> point_of;
    for (std::size_t i = 0; i < problem.num_points(); ++i) point_of.emplace(problem.vertex(i).index(), i);
    const std::vector<Vec3> untangled = pass.points;
    const SmoothingRegion part = weak_part(problem, region, untangled, options.weak_margin);
    const RegionProblem sub(mesh, part, [&](VertexHandle v) { return untangled[point_of.at(v.index())]; });
    // Progress covers the first run only: a rerun would send the bar back.
    auto raise_worst = [&](double eps, bool with_progress) {
      Vector y = Vector::Zero(sub.num_variables());
      smoothing_detail::MaxMinOptions max_min;
      max_min.max_rounds = options.max_rounds;
      max_min.max_iterations = options.max_iterations;
      max_min.max_evaluations = options.max_evaluations;
      max_min.shape_weight = options.shape_weight;
      if (with_progress) max_min.progress = [&report](double f) { report(0.5 + 0.5 * f); };
      max_min.eps = eps;
      max_min.theta = options.untangle.theta;
      Step2 step{smoothing_detail::maximise_worst(sub, y, max_min), untangled, {}, {}};
      std::vector<Vec3> moved;
      sub.positions(y, moved);
      for (std::size_t i = 0; i < sub.num_points(); ++i)
        if (sub.movable(i)) step.points[point_of.at(sub.vertex(i).index())] = moved[i];
      step.quality = quality_of(problem, step.points);
      step.edge_ratios = edge_ratios(problem, step.points);
      pass.evaluations += step.result.evaluations;
      return step;
    };
    Step2 step = raise_worst(pass.untangle.final_eps, true);
    // At a large eps the foldover-free term has no barrier at det = 0 and holds no edge back, so step 2 can
    // buy scaled Jacobian with an edge all but collapsed (the scaled Jacobian does not see size). Such a
    // result is refused and step 2 runs again with the barrier, eps = 1e-10, which needs every active frame
    // positive: step 1 untangled (frames no move changes, such as flat hexes against a fixed boundary, do not
    // count). If that stretches too, step 1's result stands. While step 1 leaves a frame folded, validity
    // comes first: step 2 may stretch (smooth_region's final judgement still refuses an edge all but
    // collapsed in a result that stays invalid).
    const std::vector<double> untangled_ratios = edge_ratios(problem, untangled);
    const auto refused = [&](const Step2& s) {
      return pass.untangle.untangled && overstretched(s.edge_ratios, untangled_ratios, options.max_stretch);
    };
    if (refused(step) && pass.untangle.final_eps > barrier_eps) {
      pass.stretch = StepTwoStretch::redone;
      step = raise_worst(barrier_eps, false);
    }
    if (refused(step)) pass.stretch = StepTwoStretch::refused;
    pass.max_min_before = step.result.min_before;
    pass.max_min_after = step.result.min_after;
    if (all_finite(step.points) && !better(pass.quality, step.quality) && !refused(step)) {
      pass.points = std::move(step.points);
      pass.quality = step.quality;
    }
  }
  return pass;
}

// Whether another pass from `result` is worth running: it is not yet good enough, and the pass that made it
// improved on where it started.
bool worth_another_pass(const RegionQuality& result, const RegionQuality& start, const SmoothOptions& options) {
  const bool good_enough = result.num_invalid == 0 && result.min_scaled_jacobian >= options.target;
  const bool improved = result.num_invalid < start.num_invalid ||
                        (result.num_invalid == start.num_invalid &&
                         result.min_scaled_jacobian > start.min_scaled_jacobian + options.min_pass_gain);
  return !good_enough && improved;
}

}  // namespace

void check_smooth_options(const SmoothOptions& options) {
  const auto refuse = [](const std::string& what) { throw std::invalid_argument("smooth: " + what); };
  const auto text = [](double value) { return std::to_string(value); };
  check_untangle_options(options.untangle);
  if (options.max_rounds < 1) refuse("max_rounds must be at least 1, not " + std::to_string(options.max_rounds));
  if (options.max_iterations < 1) refuse("max_iterations must be at least 1, not " + std::to_string(options.max_iterations));
  if (options.max_evaluations < 1) refuse("max_evaluations must be at least 1, not " + std::to_string(options.max_evaluations));
  if (!(std::isfinite(options.shape_weight) && options.shape_weight >= 0.0))
    refuse("shape_weight must be finite and not negative, not " + text(options.shape_weight));
  if (!(std::isfinite(options.weak_margin) && options.weak_margin >= 0.0))
    refuse("weak_margin must be finite and not negative, not " + text(options.weak_margin));
  if (!(options.max_stretch >= 1.0)) refuse("max_stretch must be at least 1, not " + text(options.max_stretch));
  if (options.max_passes < 1) refuse("max_passes must be at least 1, not " + std::to_string(options.max_passes));
  if (std::isnan(options.target)) refuse("target must be a number, not nan");
  if (!(std::isfinite(options.min_pass_gain) && options.min_pass_gain >= 0.0))
    refuse("min_pass_gain must be finite and not negative, not " + text(options.min_pass_gain));
}

SmoothResult smooth_region(HexMesh& mesh, const SmoothingRegion& region, const SmoothOptions& options) {
  check_smooth_options(options);
  for (HexHandle h : region.hexes)
    if (mesh.topology().is_alive(h))
      for (const Vec3& p : mesh.hex_corners(h))
        if (!p.allFinite())
          throw std::invalid_argument("smooth: hex " + std::to_string(h.index()) +
                                      " has a vertex position that is not finite");
  // A hex whose corners are listed inside out relative to a neighbour's (as a bad conversion leaves it)
  // is an error of order, not of geometry: untangling would turn it inside out in space, over the others.
  for (HexHandle h : region.hexes)
    if (mesh.topology().is_alive(h))
      for (QuadHandle q : mesh.topology().hex_quads(h))
        if (!hexes_oriented_alike(mesh.topology(), q)) {
          const auto hexes = mesh.topology().quad_hexes(q);
          throw std::invalid_argument(
              "smooth: hex " + std::to_string(hexes[0].index()) + " and hex " + std::to_string(hexes[1].index()) +
              " both see quad " + std::to_string(q.index()) +
              " with the same outward normal: one lists its corners inside out (validate reports it as "
              "inconsistent-orientation); reorder them, smoothing cannot");
        }
  SmoothResult result;
  result.before = region_quality(mesh, region.hexes);
  result.after = result.before;
  result.attempted = result.before;
  result.num_movable = region.num_movable();
  const RegionProblem problem(mesh, region);
  result.num_stuck_hexes = problem.num_stuck_hexes();
  if (problem.num_variables() == 0) return result;
  const smoothing_detail::BoundarySurface surface(mesh, region);  // before anything moves

  // The passes: the first from the mesh's positions, each next one from the previous result (a new problem,
  // so that step 1's continuation starts again from that result's determinants).
  const int max_passes = options.max_passes;
  std::unordered_map<std::uint32_t, std::size_t> point_of;
  for (std::size_t i = 0; i < problem.num_points(); ++i) point_of.emplace(problem.vertex(i).index(), i);
  std::vector<Vec3> best;  // on problem's points
  RegionQuality best_quality;
  RegionQuality start_quality = result.before;
  for (int pass_index = 0; pass_index < max_passes; ++pass_index) {
    auto report = [&options, pass_index, max_passes](double fraction) {
      if (options.progress) options.progress((pass_index + fraction) / max_passes);
    };
    Pass pass;
    if (pass_index == 0) {
      pass = smoothing_pass(mesh, region, problem, options, report);
    } else {
      const RegionProblem again(mesh, region, [&](VertexHandle v) { return best[point_of.at(v.index())]; });
      pass = smoothing_pass(mesh, region, again, options, report);
      std::vector<Vec3> points(problem.num_points());
      for (std::size_t i = 0; i < again.num_points(); ++i) points[point_of.at(again.vertex(i).index())] = pass.points[i];
      pass.points = std::move(points);
    }
    ++result.passes;
    result.evaluations += pass.evaluations;
    result.untangle = pass.untangle;
    result.max_min_before = pass.max_min_before;
    result.max_min_after = pass.max_min_after;
    if (!all_finite(pass.points)) break;
    // A later pass replaces the best unless it is worse, or stretched past the limit where the best is not.
    const bool first = pass_index == 0;
    const bool over = stretched(pass.quality, result.before), best_over = !first && stretched(best_quality, result.before);
    if (first || (over == best_over ? !better(best_quality, pass.quality) : best_over)) {
      best = std::move(pass.points);
      best_quality = pass.quality;
      result.stretch = pass.stretch;
    }
    if (!worth_another_pass(best_quality, start_quality, options)) break;
    start_quality = best_quality;
  }
  if (options.progress) options.progress(1.0);
  if (best.empty()) return result;
  project_sliding_vertices(mesh, problem, region, surface, point_of, best, best_quality, result);
  result.attempted = best_quality;
  if (worse_in_some_respect(best_quality, result.before)) {
    result.outcome = SmoothOutcome::kept_input;
    result.num_projected = 0;  // the input stays: nothing slid off the boundary
    result.max_off_surface = result.max_left_off_surface = 0.0;
    return result;
  }
  bool moved = false;
  for (std::size_t i = 0; i < problem.num_points() && !moved; ++i)
    moved = problem.movable(i) && best[i] != mesh.position(problem.vertex(i));
  if (!moved) {  // the input was the best found (a perfect grid): no write, no step in a journal
    result.after = result.before;
    result.num_projected = 0;
    result.max_off_surface = result.max_left_off_surface = 0.0;
    return result;
  }
  // All-or-nothing: the old positions kept and room in an attached log for every write before the first;
  // if measuring the result throws, the old positions go back and the log is cut back to where it was.
  std::vector<std::pair<VertexHandle, Vec3>> old;
  for (std::size_t i = 0; i < problem.num_points(); ++i)
    if (problem.movable(i)) old.emplace_back(problem.vertex(i), mesh.position(problem.vertex(i)));
  EditLog* const log = mesh.edit_log();
  const std::size_t logged = log != nullptr ? log->edits().size() : 0;
  if (log != nullptr) log->make_room_for(old.size());
  for (std::size_t i = 0; i < problem.num_points(); ++i)
    if (problem.movable(i)) mesh.set_position(problem.vertex(i), best[i]);
  try {
    result.after = region_quality(mesh, region.hexes);
  } catch (...) {
    mesh.set_edit_log(nullptr);
    for (const auto& [v, p] : old) mesh.set_position(v, p);
    if (log != nullptr) log->truncate(logged);
    mesh.set_edit_log(log);
    throw;
  }
  result.outcome = SmoothOutcome::smoothed;
  return result;
}

}  // namespace hexdual
