#include "smooth_support.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/region.h"

namespace hexdual::cli {

namespace {

std::vector<HexHandle> every_hex(const HexMesh& mesh) {
  return {mesh.topology().hexes().begin(), mesh.topology().hexes().end()};
}

nlohmann::json quality_json(const RegionQuality& q) {
  return {{"hexes", q.num_hexes}, {"invalid_hexes", q.num_invalid}, {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"max_edge_ratio", q.max_edge_ratio}};
}

nlohmann::json mesh_quality_json(const RegionQuality& q, double max_edge_ratio) {
  nlohmann::json json = quality_json(q);
  json["max_edge_ratio"] = max_edge_ratio;
  return json;
}

std::string quality_text(const RegionQuality& q) {
  return fmt::format("min scaled Jacobian {:.4f}, {} invalid of {}", q.min_scaled_jacobian, q.num_invalid,
                     counted(q.num_hexes, "hex", "hexes"));
}

// The largest edge ratio (longest over shortest edge) of the hexes that have one: how stretched the worst is.
double max_edge_ratio(const HexMesh& mesh) {
  double worst = 1.0;
  for (HexHandle h : mesh.topology().hexes()) {
    std::array<Vec3, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = mesh.position(mesh.topology().hex_vertices(h)[c]);
    const QualityValue ratio = hex_measure(HexMeasure::edge_ratio, corners);
    if (!ratio.degenerate) worst = std::max(worst, ratio.value);
  }
  return worst;
}

}  // namespace

void add_smooth_options(CLI::App& command, SmoothCliOptions& options, const std::string& what, CLI::Option* needs) {
  const std::string suffix = what.empty() ? "" : " (" + what + ")";
  const CLI::Validator finite_and_positive = finite_positive_number();
  const std::array<CLI::Option*, 5> added{
      command.add_option("--rings", options.rings, "grow the region by this many rings of hexes sharing a vertex" + suffix)
          ->check(CLI::Range(0, 1000000))
          ->capture_default_str(),
      command.add_flag("--slide-boundary", options.slide_boundary,
                       "let boundary vertices slide in the tangent plane (or along the crease) of the boundary; for local "
                       "repairs: over a whole curved part they drift along it (docs/smoothing.md)" + suffix),
      command
          .add_option("--shape-weight", options.shape_weight,
                      "weight of the size-and-shape term while the worst scaled Jacobian is raised: higher keeps hexes "
                      "less stretched (lower edge ratio) at some cost to the worst scaled Jacobian" + suffix)
          ->check(finite_and_positive)
          ->capture_default_str(),
      command
          .add_option("--max-stretch", options.max_stretch,
                      "raising the worst scaled Jacobian may multiply a hex's edge ratio (after untangling) by this at "
                      "most; a result that stretches more is redone holding sizes (inf: no limit)" + suffix)
          ->check(factor_at_least_one())
          ->capture_default_str(),
      command
          .add_option("--passes", options.passes,
                      "smoothing passes at most: another runs from the result while the last improved a region that "
                      "is still invalid or below a scaled Jacobian of 0.3" + suffix)
          ->check(CLI::Range(1, 1000))
          ->capture_default_str()};
  if (needs != nullptr)
    for (CLI::Option* option : added) option->needs(needs);
}

SmoothReport smooth_mesh(HexMesh& mesh, const std::vector<HexHandle>& seeds, bool all, const SmoothCliOptions& options,
                         const GlobalOptions& global) {
  SmoothReport report;
  const std::vector<HexHandle> hexes = every_hex(mesh);
  report.mesh_before = region_quality(mesh, hexes);
  report.max_edge_ratio_before = max_edge_ratio(mesh);
  const RegionOptions region_options{.rings = options.rings, .slide_boundary = options.slide_boundary};
  const SmoothingRegion region = all ? whole_mesh_region(mesh, region_options) : make_region(mesh, seeds, region_options);
  report.region_hexes = region.hexes.size();
  report.max_stretch = options.max_stretch;
  report.slide_boundary = options.slide_boundary;
  TerminalProgress progress(global, "smoothing");
  SmoothOptions smooth_options;
  smooth_options.progress = progress.callback();
  smooth_options.max_passes = options.passes;
  smooth_options.shape_weight = options.shape_weight;
  smooth_options.max_stretch = options.max_stretch;
  try {
    report.result = smooth_region(mesh, region, smooth_options);
  } catch (const std::invalid_argument& error) {  // what no smoothing can mend (corners listed inside out)
    throw CliError(exit_failed, error.what());
  }
  report.mesh_after = region_quality(mesh, hexes);
  report.max_edge_ratio_after = max_edge_ratio(mesh);
  return report;
}

std::string smooth_report_text(const SmoothReport& report) {
  const SmoothResult& r = report.result;
  std::string text = fmt::format("smoothing {} ({}): {}\n", counted(report.region_hexes, "hex", "hexes"),
                                 counted(r.num_movable, "movable vertex", "movable vertices"),
                                 to_string(r.outcome));
  text += fmt::format("  mesh before: {}, max edge ratio {:.2f}\n  mesh after:  {}, max edge ratio {:.2f}\n",
                      quality_text(report.mesh_before), report.max_edge_ratio_before, quality_text(report.mesh_after),
                      report.max_edge_ratio_after);
  if (r.outcome == SmoothOutcome::kept_input)
    // Six digits: the two often agree to four (0.57733 against 0.57735).
    text += fmt::format("  kept the input geometry: the best result found (min scaled Jacobian {:.6f}, {} invalid, "
                        "max edge ratio {:.4g}) was worse than the region as given ({:.6f}, {} invalid, {:.4g})\n",
                        r.attempted.min_scaled_jacobian, r.attempted.num_invalid, r.attempted.max_edge_ratio,
                        r.before.min_scaled_jacobian, r.before.num_invalid, r.before.max_edge_ratio);
  if (r.outcome == SmoothOutcome::smoothed && r.max_off_surface > 0.0)
    text += fmt::format("  sliding took vertices up to {:.3g} off the boundary: {} put back onto it as it was{}\n",
                        r.max_off_surface, counted(r.num_projected, "vertex", "vertices"),
                        r.max_left_off_surface > 0.0
                            ? fmt::format("; some stay up to {:.3g} off it, where putting them back cost quality",
                                          r.max_left_off_surface)
                            : "");
  if (r.outcome == SmoothOutcome::smoothed && r.stretch != StepTwoStretch::within_limit)
    text += fmt::format("  raising the worst scaled Jacobian stretched a hex past {:.6g} times its untangled edge ratio: {}\n",
                        report.max_stretch,
                        r.stretch == StepTwoStretch::redone ? "redone holding sizes"
                                                            : "redone holding sizes, which stretched too, so the "
                                                              "untangled geometry was kept");
  if (r.num_stuck_hexes > 0)
    text += fmt::format("  {} cannot become valid with these vertices fixed (a corner whose frame no move "
                        "changes: flat against the fixed or planar boundary){}\n",
                        counted(r.num_stuck_hexes, "hex", "hexes"),
                        // A face shrink at the boundary leaves such corners; sliding undoes most of them
                        // (docs/smoothing.md, "Face shrinks at the boundary").
                        report.slide_boundary ? "" : "; --slide-boundary lets boundary vertices move along the boundary");
  return text;
}

nlohmann::json smooth_report_json(const SmoothReport& report) {
  const SmoothResult& r = report.result;
  return {{"outcome", to_string(r.outcome)},
          {"region_hexes", report.region_hexes},
          {"movable_vertices", r.num_movable},
          {"stuck_hexes", r.num_stuck_hexes},
          {"before", mesh_quality_json(report.mesh_before, report.max_edge_ratio_before)},
          {"after", mesh_quality_json(report.mesh_after, report.max_edge_ratio_after)},
          {"region_before", quality_json(r.before)},
          {"region_after", quality_json(r.after)},
          {"attempted", quality_json(r.attempted)},
          {"projected_vertices", r.num_projected},
          {"max_off_surface", r.max_off_surface},
          {"max_left_off_surface", r.max_left_off_surface},
          {"passes", r.passes},
          {"step_two_stretch", to_string(r.stretch)},
          {"evaluations", r.evaluations}};
}

}  // namespace hexdual::cli
