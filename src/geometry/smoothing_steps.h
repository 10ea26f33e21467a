// The two steps of smooth_region on a RegionProblem's variables, without touching the mesh (private).
#pragma once

#include <Eigen/Geometry>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hexdual/geometry/untangle.h"
#include "region_problem.h"

namespace hexdual::smoothing_detail {

/// untangle_region's work: minimises the foldover-free energy with the eps continuation, from x.
UntangleResult untangle(const RegionProblem& problem, Vector& x, const UntangleOptions& options);

struct MaxMinOptions {
  int max_rounds = 12;
  int max_iterations = 80;
  int max_evaluations = 150;
  double shape_weight = 0.1;  ///< weight of the foldover-free energy added to the barrier
  double eps = 1e-10;         ///< and its regularisation
  double theta = 0.5;
  ProgressCallback progress;
};

struct MaxMinResult {
  double min_before = 0.0;  ///< smallest scaled Jacobian over the active frames
  double min_after = 0.0;
  int rounds = 0;
  int evaluations = 0;
};

/// Raises the smallest scaled Jacobian of the active frames by a sequence of log barriers (smooth.h).
MaxMinResult maximise_worst(const RegionProblem& problem, Vector& x, const MaxMinOptions& options);

// The foldover-free energy of untangle.h, inline for the inner loops.
inline double chi(double det, double eps) {
  const double r = std::sqrt(eps * eps + det * det);
  if (det > 0.0) return 0.5 * (det + r);
  // (d + r) / 2 = eps^2 / (2 (r - d)), without the cancellation of d + r for d < 0.
  return 0.5 * eps * eps / (r - det);
}

inline double chi_derivative(double det, double eps) { return 0.5 + det / (2.0 * std::sqrt(eps * eps + det * det)); }

// For columns e = (a, b, c) of a hex of mean edge length h = 1 / inverse_size, with J = e / h:
// |J|^2 = |e|^2 / h^2, det J = det e / h^3 and d det J / d e = cofactor(e) / h^3, so the gradient of
// F(J) with respect to e is alpha e + beta cofactor(e) for two scalars; both energies below use that form.
struct FoldoverTerms {
  double value, alpha, beta;
};

/// x^(-1/3) for x > 0: a bit-level first guess (within a few per cent) and four Newton steps on
/// y^-3 = x, each squaring the relative error, with no division; libm's cbrt and the divisions around it
/// cost a third of an energy evaluation.
inline double inverse_cube_root(double x) {
  if (!(x > 1e-300 && x < 1e300)) return 1.0 / std::cbrt(x);
  double y = std::bit_cast<double>(0x553ef0ff289dd796ULL - std::bit_cast<std::uint64_t>(x) / 3);
  for (int i = 0; i < 4; ++i) y *= (4.0 - x * y * y * y) * (1.0 / 3.0);
  return y;
}

inline FoldoverTerms foldover_terms(double squared_norm, double det_e, double inverse_size, double eps, double theta) {
  const double s2 = inverse_size * inverse_size;
  const double s3 = s2 * inverse_size;
  const double det = det_e * s3;
  const double r = std::sqrt(eps * eps + det * det);
  // chi as in chi() above; chi' = 1/2 + d / (2r) = chi / r.
  const double c1 = det > 0.0 ? 0.5 * (det + r) : 0.5 * eps * eps / (r - det);
  const double inverse_c1 = 1.0 / c1;
  const double c3 = c1 / r;
  const double root = inverse_cube_root(c1);
  const double inverse_c2 = root * root;  // c1^(-2/3)
  const double shape = squared_norm * s2 * inverse_c2;
  const double volume = (1.0 + det * det) * inverse_c1;
  return {(1.0 - theta) * shape + theta * volume, (1.0 - theta) * 2.0 * inverse_c2 * s2,
          ((1.0 - theta) * (-2.0 / 3.0) * shape * c3 + theta * (2.0 * det - volume * c3)) * inverse_c1 * s3};
}

inline Mat3 cofactor_columns(const Mat3& e) {
  Mat3 k;  // column i: d det / d column i
  k.col(0) = e.col(1).cross(e.col(2));
  k.col(1) = e.col(2).cross(e.col(0));
  k.col(2) = e.col(0).cross(e.col(1));
  return k;
}

inline double foldover_energy(const Mat3& e, double inverse_size, double eps, double theta, Mat3& gradient) {
  const Mat3 k = cofactor_columns(e);
  const FoldoverTerms f = foldover_terms(e.squaredNorm(), e.col(0).dot(k.col(0)), inverse_size, eps, theta);
  gradient = f.alpha * e + f.beta * k;
  return f.value;
}

/// Step 2's energy of a frame: -log(s - t) for its scaled Jacobian s, plus weight times the foldover-free
/// energy; +infinity when s <= t or a column is not longer than min_length.
inline double barrier_energy(const Mat3& e, double inverse_size, double t, double min_length, double eps, double theta,
                             double weight, Mat3& gradient) {
  const Vec3 squared(e.col(0).squaredNorm(), e.col(1).squaredNorm(), e.col(2).squaredNorm());
  if (!(squared.minCoeff() > min_length * min_length)) return std::numeric_limits<double>::infinity();
  const Mat3 k = cofactor_columns(e);
  const double det = e.col(0).dot(k.col(0));
  // One division for the three inverse squared lengths and the inverse of their product's square root.
  const double inverse_product = 1.0 / (squared[0] * squared[1] * squared[2]);
  const double inverse_lengths = std::sqrt(inverse_product);
  const Vec3 inverse_squared(squared[1] * squared[2] * inverse_product, squared[0] * squared[2] * inverse_product,
                             squared[0] * squared[1] * inverse_product);
  const double s = det * inverse_lengths;
  if (!(s > t)) return std::numeric_limits<double>::infinity();
  const FoldoverTerms f = foldover_terms(squared.sum(), det, inverse_size, eps, theta);
  // d s / d column i = cofactor_i / lengths - s column_i / |column_i|^2.
  const double w = -1.0 / (s - t);
  const double beta = weight * f.beta + w * inverse_lengths;
  for (int i = 0; i < 3; ++i)
    gradient.col(i) = (weight * f.alpha - w * s * inverse_squared[i]) * e.col(i) + beta * k.col(i);
  return -std::log(s - t) + weight * f.value;
}

/// det(e) / h^3 with h = 1 / inverse_size: the frame's det J in untangle.h's normalisation.
inline double normalised_det(const Mat3& e, const RegionProblem::Hex& hex) {
  const double s = hex.inverse_size;
  return e.determinant() * s * s * s;
}

/// The scaled Jacobian of a frame: det of its columns after normalising each; -2 when a column is
/// (nearly) zero, below every real value, so that minima treat it as the worst.
double frame_scaled_jacobian(const Mat3& e, double min_length);

}  // namespace hexdual::smoothing_detail
