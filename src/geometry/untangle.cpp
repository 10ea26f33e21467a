#include "hexdual/geometry/untangle.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "smoothing_steps.h"

namespace hexdual {

void check_untangle_options(const UntangleOptions& options) {
  const auto refuse = [](const std::string& what) { throw std::invalid_argument("untangle: " + what); };
  if (!(options.theta >= 0.0 && options.theta < 1.0)) refuse("theta must be in [0, 1), not " + std::to_string(options.theta));
  if (options.max_rounds < 1) refuse("max_rounds must be at least 1, not " + std::to_string(options.max_rounds));
  if (options.max_iterations < 1)  // LBFGSpp reads 0 as no limit
    refuse("max_iterations must be at least 1, not " + std::to_string(options.max_iterations));
  if (!(std::isfinite(options.energy_tolerance) && options.energy_tolerance >= 0.0))
    refuse("energy_tolerance must be finite and not negative, not " + std::to_string(options.energy_tolerance));
}

double foldover_chi(double det, double eps) { return smoothing_detail::chi(det, eps); }

double foldover_chi_derivative(double det, double eps) { return smoothing_detail::chi_derivative(det, eps); }

double foldover_frame_energy(const Eigen::Matrix3d& e, double inverse_size, double eps, double theta,
                             Eigen::Matrix3d& gradient) {
  return smoothing_detail::foldover_energy(e, inverse_size, eps, theta, gradient);
}

namespace smoothing_detail {

double frame_scaled_jacobian(const Mat3& e, double min_length) {
  const double a = e.col(0).norm();
  const double b = e.col(1).norm();
  const double c = e.col(2).norm();
  if (!(a > min_length && b > min_length && c > min_length)) return -2.0;
  return e.determinant() / (a * b * c);
}

UntangleResult untangle(const RegionProblem& problem, Vector& x, const UntangleOptions& options) {
  check_untangle_options(options);
  UntangleResult result;
  auto min_det = [&](const Vector& at) {
    return problem.min_over_frames(at, [](const Mat3& e, const RegionProblem::Hex& hex) { return normalised_det(e, hex); });
  };
  result.min_jacobian_before = min_det(x);
  result.min_jacobian_after = result.min_jacobian_before;
  if (problem.num_variables() == 0 || problem.num_active_frames() == 0) {
    result.untangled = result.min_jacobian_before > 0.0;
    result.final_eps = result.untangled ? 1e-10 : 1.0;
    return result;
  }
  const double theta = options.theta;
  // A valid start needs no regularisation: the barrier (eps -> 0) only improves shapes from there.
  constexpr double tiny_eps = 1e-10;
  double eps = result.min_jacobian_before > 0.0 ? tiny_eps : 1.0;
  Vector g(x.size());
  double detmin = result.min_jacobian_before;
  const auto param = lbfgs_settings(options.max_iterations, 1e-6);
  for (int round = 0; round < options.max_rounds; ++round) {
    auto energy = [&](const Vector& at, Vector& grad) {
      return problem.evaluate(at, grad, [&](const Mat3& e, const RegionProblem::Hex& hex, Mat3& ge) {
        return foldover_energy(e, hex.inverse_size, eps, theta, ge);
      });
    };
    const double e_prev = energy(x, g);
    result.evaluations += 1 + minimise(energy, x, param);
    const double e_now = energy(x, g);
    ++result.evaluations;
    detmin = min_det(x);
    ++result.rounds;
    if (options.progress) options.progress(static_cast<double>(round + 1) / options.max_rounds);
    if (!std::isfinite(e_now) || !std::isfinite(e_prev)) break;
    if (detmin > 0.0 && std::abs(e_prev - e_now) <= options.energy_tolerance * std::abs(e_now)) break;
    const double sigma = std::max(1.0 - e_now / e_prev, 0.1);
    const double mu = (1.0 - sigma) * chi(detmin, eps);
    eps = detmin < mu ? std::max(2.0 * std::sqrt(mu * (mu - detmin)), tiny_eps) : tiny_eps;
  }
  result.min_jacobian_after = detmin;
  result.untangled = detmin > 0.0;
  result.final_eps = eps;
  return result;
}

}  // namespace smoothing_detail

UntangleResult untangle_region(HexMesh& mesh, const SmoothingRegion& region, const UntangleOptions& options) {
  const smoothing_detail::RegionProblem problem(mesh, region);
  smoothing_detail::Vector x = smoothing_detail::Vector::Zero(problem.num_variables());
  UntangleResult result = smoothing_detail::untangle(problem, x, options);
  if (x.allFinite()) problem.write(mesh, x);
  return result;
}

}  // namespace hexdual
