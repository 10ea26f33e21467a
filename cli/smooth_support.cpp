#include "smooth_support.h"

#include <fmt/core.h>

#include "hexdual/geometry/region.h"

namespace hexdual::cli {

namespace {

std::vector<HexHandle> every_hex(const HexMesh& mesh) {
  return {mesh.topology().hexes().begin(), mesh.topology().hexes().end()};
}

const char* outcome_name(SmoothOutcome outcome) {
  switch (outcome) {
    case SmoothOutcome::smoothed: return "smoothed";
    case SmoothOutcome::unchanged: return "unchanged";
    case SmoothOutcome::kept_input: return "kept_input";
  }
  return "unknown";
}

nlohmann::json quality_json(const RegionQuality& q) {
  return {{"hexes", q.num_hexes}, {"invalid_hexes", q.num_invalid}, {"min_scaled_jacobian", q.min_scaled_jacobian}};
}

std::string quality_text(const RegionQuality& q) {
  return fmt::format("min scaled Jacobian {:.4f}, {} invalid of {} hexes", q.min_scaled_jacobian, q.num_invalid,
                     q.num_hexes);
}

}  // namespace

void add_smooth_options(CLI::App& command, SmoothCliOptions& options, const std::string& what) {
  const std::string suffix = what.empty() ? "" : " (" + what + ")";
  command.add_option("--rings", options.rings, "grow the region by this many rings of hexes sharing a vertex" + suffix)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_flag("--slide-boundary", options.slide_boundary,
                   "let boundary vertices slide in the tangent plane (or along the crease) of the boundary" + suffix);
  command.add_option("--passes", options.passes,
                     "smoothing passes at most: another runs from the result while the last improved a region that "
                     "is still invalid or below a scaled Jacobian of 0.3" + suffix)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

SmoothReport smooth_mesh(HexMesh& mesh, const std::vector<HexHandle>& seeds, bool all, const SmoothCliOptions& options,
                         const GlobalOptions& global) {
  SmoothReport report;
  const std::vector<HexHandle> hexes = every_hex(mesh);
  report.mesh_before = region_quality(mesh, hexes);
  const RegionOptions region_options{.rings = options.rings, .slide_boundary = options.slide_boundary};
  const SmoothingRegion region = all ? whole_mesh_region(mesh, region_options) : make_region(mesh, seeds, region_options);
  report.region_hexes = region.hexes.size();
  TerminalProgress progress(global, "smoothing");
  SmoothOptions smooth_options;
  smooth_options.progress = progress.callback();
  smooth_options.max_passes = options.passes;
  report.result = smooth_region(mesh, region, smooth_options);
  report.mesh_after = region_quality(mesh, hexes);
  return report;
}

std::string smooth_report_text(const SmoothReport& report) {
  const SmoothResult& r = report.result;
  std::string text = fmt::format("smoothing {} hexes ({} movable vertices): {}\n", report.region_hexes, r.num_movable,
                                 outcome_name(r.outcome));
  text += fmt::format("  mesh before: {}\n  mesh after:  {}\n", quality_text(report.mesh_before),
                      quality_text(report.mesh_after));
  if (r.outcome == SmoothOutcome::kept_input)
    text += fmt::format("  kept the input geometry: the best result found ({}) was worse\n", quality_text(r.attempted));
  if (r.num_stuck_hexes > 0)
    text += fmt::format("  {} hexes cannot become valid with these vertices fixed (a flat corner against the {} boundary)\n",
                        r.num_stuck_hexes, "fixed or planar");
  return text;
}

nlohmann::json smooth_report_json(const SmoothReport& report) {
  const SmoothResult& r = report.result;
  return {{"outcome", outcome_name(r.outcome)},
          {"region_hexes", report.region_hexes},
          {"movable_vertices", r.num_movable},
          {"stuck_hexes", r.num_stuck_hexes},
          {"before", quality_json(report.mesh_before)},
          {"after", quality_json(report.mesh_after)},
          {"region_before", quality_json(r.before)},
          {"region_after", quality_json(r.after)},
          {"attempted", quality_json(r.attempted)},
          {"passes", r.passes},
          {"evaluations", r.evaluations}};
}

}  // namespace hexdual::cli
