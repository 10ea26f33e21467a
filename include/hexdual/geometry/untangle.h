// Untangling a region: the foldover-free energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and
// Sokolov, "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021), on the corner frames of hexes.
//
// Each hex contributes 9 frames: its 8 corners (the corner's three edge vectors, the corner tetrahedron
// whose determinant is the corner Jacobian) and its centre (the principal axes). A frame's Jacobian is
// J = E / h, E its three vectors as columns and h the hex's mean edge length in the input, so the ideal
// frame is a cube corner of edge h (J = identity). The energy of a frame is
//   F(J) = (1 - theta) |J|^2 / chi(det J, eps)^(2/3)  +  theta (det^2 J + 1) / chi(det J, eps)
//   chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2
// chi is a smooth positive stand-in for d that tends to d for d > 0 as eps -> 0, so F is finite for folded
// frames while eps > 0 and becomes a barrier as eps -> 0. Minimising the sum with L-BFGS for a decreasing
// sequence of eps (the paper's update: sigma = max(1 - E/E_prev, 0.1), mu = (1 - sigma) chi(d_min, eps),
// eps = 2 sqrt(mu (mu - d_min)) while d_min < mu, else eps = 1e-10) drives every frame's determinant
// positive when that is possible, and then keeps improving shapes with the barrier in place.
#pragma once

#include <functional>

#include "hexdual/geometry/region.h"
#include "hexdual/mesh/progress_callback.h"

namespace hexdual {

/// chi(d, eps) above, computed without cancellation for d <= 0; always > 0 when eps > 0.
[[nodiscard]] double foldover_chi(double det, double eps);
/// d chi / d det.
[[nodiscard]] double foldover_chi_derivative(double det, double eps);

/// F(J) above for a frame with columns e (the three edge vectors) in a hex of mean edge length 1 /
/// inverse_size; writes dF/de (column k: d/d column k) into gradient.
double foldover_frame_energy(const Eigen::Matrix3d& e, double inverse_size, double eps, double theta,
                             Eigen::Matrix3d& gradient);

struct UntangleOptions {
  double theta = 0.5;          ///< weight of the volume term against the shape term, in [0, 1)
  int max_rounds = 150;        ///< eps updates at most (a hard region took 66; see docs/smoothing.md)
  int max_iterations = 150;    ///< L-BFGS iterations per round at most
  double energy_tolerance = 1e-3;  ///< stop once no frame is folded and the energy changes less than this, relatively
  ProgressCallback progress;
};

struct UntangleResult {
  double min_jacobian_before = 0.0;  ///< smallest det J over the region's active frames, before
  double min_jacobian_after = 0.0;   ///< and after (det J of the normalised frames: 1 for a cube of edge h)
  bool untangled = false;            ///< every active frame has det J > 0 at the end
  double final_eps = 1.0;            ///< the regularisation the continuation ended with
  int rounds = 0;
  int evaluations = 0;               ///< energy evaluations
};

/// Throws std::invalid_argument naming the first option out of range: theta not in [0, 1), max_rounds or
/// max_iterations below 1, energy_tolerance negative or not finite. untangle_region and smooth_region call it.
void check_untangle_options(const UntangleOptions& options);

/// Minimises the foldover-free energy over the region's movable vertices and moves them. Frames whose
/// determinant no move can change are left out (all 4 points fixed; the corner and two neighbours fixed on
/// one line; all 4 in a plane every movable one slides in; see docs/smoothing.md). It does not judge the result: smooth_region (smooth.h) does, and
/// keeps the input when the result is worse. Never writes a non-finite position.
UntangleResult untangle_region(HexMesh& mesh, const SmoothingRegion& region, const UntangleOptions& options = {});

}  // namespace hexdual
