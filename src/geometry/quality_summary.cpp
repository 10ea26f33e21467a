#include "hexdual/geometry/quality_summary.h"

#include <algorithm>
#include <limits>

#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/geometry/hex_quality.h"

namespace hexdual {

QualitySummary summarize_scaled_jacobian(const HexMesh& mesh) {
  QualitySummary summary;
  double minimum = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (HexHandle h : mesh.topology().hexes()) {
    ++summary.num_hexes;
    const std::array<Vec3, 8> corners = mesh.hex_corners(h);
    const ScaledJacobian quality = scaled_jacobian(corners);
    if (quality.degenerate) {
      ++summary.num_degenerate;
      continue;
    }
    ++summary.num_measured;
    if (min_corner_jacobian(corners) <= 0.0) ++summary.num_inverted;
    minimum = std::min(minimum, quality.value);
    sum += quality.value;
  }
  if (summary.num_measured > 0) {
    summary.min_scaled_jacobian = minimum;
    summary.mean_scaled_jacobian = sum / static_cast<double>(summary.num_measured);
  }
  return summary;
}

}  // namespace hexdual
