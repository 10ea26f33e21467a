#include "hexdual/geometry/quality_summary.h"

#include <algorithm>
#include <cmath>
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

Histogram make_histogram(std::span<const double> values, double low, double high, int num_bins) {
  Histogram histogram{.low = low, .high = high, .counts = std::vector<std::size_t>(std::max(num_bins, 1), 0)};
  const auto last = static_cast<double>(histogram.counts.size() - 1);
  const auto bins = static_cast<double>(histogram.counts.size());
  for (double v : values) {
    // A zero-width range (all values equal) puts everything in the first bin.
    double position = high > low ? std::floor((v - low) * bins / (high - low)) : 0.0;
    if (!(position >= 0.0)) position = 0.0;  // also NaN, from coordinates so large that products overflow
    histogram.counts[static_cast<std::size_t>(std::min(position, last))] += 1;
  }
  return histogram;
}

std::vector<QualityValue> measure_values(const HexMesh& mesh, HexMeasure measure) {
  std::vector<QualityValue> values;
  values.reserve(mesh.topology().num_hexes());
  for (HexHandle h : mesh.topology().hexes()) values.push_back(hex_measure(measure, mesh.hex_corners(h)));
  return values;
}

MeasureSummary summarize_measure(HexMeasure measure, std::span<const QualityValue> values) {
  MeasureSummary summary;
  summary.measure = measure;
  summary.num_hexes = values.size();
  std::vector<double> measured;
  measured.reserve(values.size());
  for (const QualityValue& v : values) {
    if (v.degenerate)
      ++summary.num_degenerate;
    else
      measured.push_back(v.value);
  }
  summary.num_measured = measured.size();
  if (!measured.empty()) {
    const auto [low, high] = std::minmax_element(measured.begin(), measured.end());
    summary.min = *low;
    summary.max = *high;
    double sum = 0.0;
    for (double v : measured) sum += v;
    summary.mean = sum / static_cast<double>(measured.size());
  }
  switch (measure) {
    case HexMeasure::scaled_jacobian: summary.histogram = make_histogram(measured, -1.0, 1.0, 20); break;
    case HexMeasure::skew:
    case HexMeasure::shape: summary.histogram = make_histogram(measured, 0.0, 1.0, 10); break;
    default: summary.histogram = make_histogram(measured, summary.min, summary.max, 10); break;
  }
  return summary;
}

MeasureSummary summarize_measure(const HexMesh& mesh, HexMeasure measure) {
  const std::vector<QualityValue> values = measure_values(mesh, measure);
  return summarize_measure(measure, values);
}

}  // namespace hexdual
