// What `smooth`, `apply --smooth` (and `flip --smooth`) share: the smoothing options on the command line,
// running smooth_region around some hexes (or the whole mesh) with progress, and reporting the result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "hexdual/geometry/smooth.h"

namespace hexdual::cli {

struct SmoothCliOptions {
  int rings = 2;
  bool slide_boundary = false;
  int passes = 1;  ///< SmoothOptions::max_passes
  double shape_weight = SmoothOptions{}.shape_weight;  ///< SmoothOptions::shape_weight
  double max_stretch = SmoothOptions{}.max_stretch;    ///< SmoothOptions::max_stretch
};

/// Adds --rings, --slide-boundary, --passes, --shape-weight and --max-stretch to a subcommand; `what` says what they apply to
/// ("with --smooth"); when `needs` is given (the --smooth flag), each of them is refused without it.
void add_smooth_options(CLI::App& command, SmoothCliOptions& options, const std::string& what = "",
                        CLI::Option* needs = nullptr);

/// The mesh-wide and the region's quality before and after, and what smooth_region did.
struct SmoothReport {
  RegionQuality mesh_before, mesh_after;
  double max_edge_ratio_before = 1, max_edge_ratio_after = 1;  ///< over the mesh (the worst stretching)
  std::size_t region_hexes = 0;
  double max_stretch = 1;  ///< the limit it ran with (SmoothOptions::max_stretch)
  bool slide_boundary = false;  ///< whether boundary vertices could slide (--slide-boundary)
  SmoothResult result;
};

/// Smooths the region grown from `seeds` (every hex when `all`), with progress on a terminal.
SmoothReport smooth_mesh(HexMesh& mesh, const std::vector<HexHandle>& seeds, bool all, const SmoothCliOptions& options,
                         const GlobalOptions& global);

[[nodiscard]] std::string smooth_report_text(const SmoothReport& report);
[[nodiscard]] nlohmann::json smooth_report_json(const SmoothReport& report);

}  // namespace hexdual::cli
