// Quality over a whole mesh: per-hex values of any measure of hex_quality.h, their summary (minimum,
// maximum, mean, degenerate count) and a histogram; and the scaled Jacobian summary the validator reports
// (QualitySummary), with how many hexes are inverted.
//
// Degenerate hexes (see hex_quality.h) are counted and left out of the minimum, maximum, mean and histogram.
// A hex is counted as inverted when its scaled Jacobian is not degenerate and some corner Jacobian is <= 0,
// so the inverted and degenerate counts of QualitySummary are disjoint.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "hexdual/geometry/hex_quality.h"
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

/// Counts of values in equal-width bins over [low, high]: bin i covers [low + i w, low + (i + 1) w), the last
/// bin includes `high`, and values outside the range are counted in the end bins.
struct Histogram {
  double low = 0.0;
  double high = 0.0;
  std::vector<std::size_t> counts;
};

[[nodiscard]] Histogram make_histogram(std::span<const double> values, double low, double high, int num_bins);

struct MeasureSummary {
  HexMeasure measure = HexMeasure::scaled_jacobian;
  std::size_t num_hexes = 0;       ///< values summarised
  std::size_t num_measured = 0;    ///< of those, not degenerate
  std::size_t num_degenerate = 0;
  double min = 0.0;   ///< over the measured hexes; 0 when there are none
  double max = 0.0;
  double mean = 0.0;
  /// Of the measured values: scaled_jacobian over [-1, 1] in 20 bins, skew and shape over [0, 1] in 10, the
  /// others over [min, max] in 10.
  Histogram histogram;
};

/// The measure's value for each live hex, in the order of mesh.topology().hexes().
[[nodiscard]] std::vector<QualityValue> measure_values(const HexMesh& mesh, HexMeasure measure);

[[nodiscard]] MeasureSummary summarize_measure(HexMeasure measure, std::span<const QualityValue> values);
[[nodiscard]] MeasureSummary summarize_measure(const HexMesh& mesh, HexMeasure measure);

}  // namespace hexdual
