// QualitySummary: the scaled Jacobian over a whole mesh (minimum, mean) and how many hexes are inverted
// or degenerate.
//
// Degenerate hexes (see hex_quality.h) are counted and left out of the minimum and mean. A hex is counted
// as inverted when it is not degenerate and some corner Jacobian is <= 0, so the two counts are disjoint.
#pragma once

#include <cstddef>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

struct QualitySummary {
  std::size_t num_hexes = 0;       ///< live hexes
  std::size_t num_measured = 0;    ///< hexes that are not degenerate
  std::size_t num_inverted = 0;    ///< not degenerate, some corner Jacobian <= 0
  std::size_t num_degenerate = 0;  ///< scaled Jacobian undefined
  double min_scaled_jacobian = 0.0;   ///< over the measured hexes; 0 when there are none
  double mean_scaled_jacobian = 0.0;  ///< over the measured hexes; 0 when there are none
};

[[nodiscard]] QualitySummary summarize_scaled_jacobian(const HexMesh& mesh);

}  // namespace hexdual
