// Local smoothing: make every hex of a region valid, then raise its worst scaled Jacobian.
//
// smooth_region works on a SmoothingRegion (region.h) in two steps over the region's movable vertices:
//   1. untangling with the foldover-free energy and its eps continuation (untangle.h), which makes every
//      corner and centre frame positive where that is possible and evens shapes out towards cubes;
//   2. raising the worst quality, on the hexes within weak_margin of the worst (their movable vertices move;
//      every hex at those vertices counts): a sequence of barriers
//        sum over frames f of  -log(s_f - t) + shape_weight * F_f
//      with s_f the frame's scaled Jacobian (the 9 values whose minimum is hex_quality.h's scaled Jacobian)
//      and F_f its foldover-free energy (untangle.h, at step 1's last eps), each minimised by L-BFGS from
//      the previous minimiser, with t raised towards the current minimum m after each round (from
//      t = m - max(0.1, (1 - m) / 2) to t + 0.7 (m - t)). The barrier alone lets edges collapse (the
//      scaled Jacobian does not see size); the foldover-free term keeps sizes and shapes, but only where
//      step 1 ended at a small eps: at a large one it has no barrier at det = 0 either. So when step 1
//      untangled (every frame a move can change is positive), a result of step 2 in which some hex's edge
//      ratio has grown past max_stretch times its ratio after step 1 is refused, and step 2 runs again
//      with the foldover-free term at eps = 1e-10 (a barrier at det = 0); if that also stretches past the
//      limit, step 1's result stands (SmoothResult::stretch). While step 1 leaves a frame folded, step 2
//      may stretch: validity first.
// One pass of the two steps can end early on a hard region: step 1's continuation stops once every frame
// is positive, possibly at a large eps, and step 2 then starts from a barely valid shape. So after a pass
// whose result still has an invalid hex or a minimum below options.target, and which improved on where
// it started (fewer invalid hexes, or as many and the minimum up by more than min_pass_gain), another pass
// runs from that result, with a new problem (sizes and continuation from the result), up to max_passes
// (1 by default: opt-in). A region that reaches the target in one pass costs one pass.
// It is all-or-nothing in spirit: the region's quality is measured with scaled_jacobian (hex_quality.h)
// before and for each step's result; the best result over the passes (fewest invalid hexes, then the
// highest minimum) is kept only if it is not worse than the input in either respect, and, when it still has
// invalid hexes, the worst edge ratio of its valid ones has not grown past 100 times the input's (the scaled
// Jacobian is blind to an edge collapsing) and, unless the minimum rose, the worst scaled Jacobian of its
// valid hexes has not fallen (a hex no move can make valid is no reason to spoil the others),
// otherwise the input geometry stays and the result says so. Sliding vertices move in the tangent planes of
// the boundary around them, which leaves a curved surface by about d^2 / (2R); before that judgement the
// best result's sliding vertices are put back onto the boundary as it was (the nearest point of the
// original boundary quads around them, or of the original crease edges for a vertex on a crease), one at
// a time, the whole way or half way, whichever first costs no hex validity and no hex more than 0.02 of
// the scaled Jacobian it had before any was put back; none is put back if the result would then be worse
// than the input. A hex is invalid here when it is degenerate or its scaled Jacobian is <= 0. No position
// written is ever NaN or infinite. Nothing is printed; progress goes to options.progress.
#pragma once

#include <cstddef>
#include <span>

#include "hexdual/geometry/region.h"
#include "hexdual/geometry/untangle.h"

namespace hexdual {

struct RegionQuality {
  std::size_t num_hexes = 0;
  std::size_t num_invalid = 0;       ///< degenerate, or scaled Jacobian <= 0
  double min_scaled_jacobian = 1.0;  ///< over the hexes (0 for a degenerate one); 1 when there are none
  double min_valid_scaled_jacobian = 1.0;  ///< over the valid hexes; 1 when there are none
  double max_edge_ratio = 1.0;       ///< longest over shortest edge, the worst valid hex's
};

/// The quality of the given live hexes, measured with scaled_jacobian.
[[nodiscard]] RegionQuality region_quality(const HexMesh& mesh, std::span<const HexHandle> hexes);

struct SmoothOptions {
  UntangleOptions untangle;    ///< step 1 (its progress is ignored; see progress below)
  bool maximise_worst = true;  ///< run step 2
  int max_rounds = 12;         ///< barrier rounds of step 2 at most
  int max_iterations = 80;     ///< L-BFGS iterations per barrier round at most
  int max_evaluations = 150;   ///< energy evaluations of step 2 at most, over all its rounds (a rerun has its own)
  double shape_weight = 3.0;   ///< weight of the foldover-free energy (at step 1's last eps; 1e-10 in a rerun) in step 2
  double weak_margin = 0.3;    ///< step 2 moves the hexes within this of the worst, and their neighbours
  /// Step 2 may take each hex's edge ratio (longest over shortest edge) to at most this times what step 1
  /// left it (>= 1, infinity for no limit; per pass; see above).
  double max_stretch = 3.0;
  /// Passes of steps 1 and 2 at most; the budgets above are per pass. 1 (the default) is a single pass:
  /// more passes change the path of long operation sequences, and on one of 100 face shrinks on the
  /// Cylinder (docs/smoothing.md) that left a hex invalid where a single pass had not; 4 is a good value
  /// for a single hard flip. Fewer than 1 is refused (std::invalid_argument).
  int max_passes = 1;
  /// No further pass once the result has no invalid hex and its minimum scaled Jacobian is at least this.
  double target = 0.3;
  /// A pass counts as an improvement when the minimum rises by more than this (or invalid hexes go).
  double min_pass_gain = 1e-3;
  ProgressCallback progress;
};

/// Throws std::invalid_argument naming the first option out of range (the untangle options as
/// check_untangle_options; max_rounds, max_iterations, max_evaluations or max_passes below 1; shape_weight,
/// weak_margin or min_pass_gain negative or not finite; max_stretch below 1; target nan). smooth_region
/// calls it before anything else.
void check_smooth_options(const SmoothOptions& options);

/// What the stretch limit (SmoothOptions::max_stretch) did to step 2.
enum class StepTwoStretch {
  within_limit,  ///< step 2's result stretched no hex past the limit (or step 1 left a frame folded)
  redone,        ///< it did; step 2 ran again with the barrier, and that result is within the limit
  refused,       ///< step 2 stretched past the limit even so: step 1's result stands
};

enum class SmoothOutcome {
  smoothed,    ///< the region's geometry changed and is not worse than the input in either respect
  unchanged,   ///< nothing moved: no movable vertex, or the input was the best found
  kept_input,  ///< the best result was worse than the input, so the input geometry was kept
};

/// "within_limit", "redone", "refused": the names reports (JSON, Python) give them.
[[nodiscard]] constexpr const char* to_string(StepTwoStretch stretch) {
  switch (stretch) {
    case StepTwoStretch::within_limit: return "within_limit";
    case StepTwoStretch::redone: return "redone";
    case StepTwoStretch::refused: return "refused";
  }
  return "unknown";
}

/// "smoothed", "unchanged", "kept_input".
[[nodiscard]] constexpr const char* to_string(SmoothOutcome outcome) {
  switch (outcome) {
    case SmoothOutcome::smoothed: return "smoothed";
    case SmoothOutcome::unchanged: return "unchanged";
    case SmoothOutcome::kept_input: return "kept_input";
  }
  return "unknown";
}

struct SmoothResult {
  SmoothOutcome outcome = SmoothOutcome::unchanged;
  RegionQuality before;      ///< the region as given
  RegionQuality after;       ///< the region as left (equal to before unless smoothed)
  RegionQuality attempted;   ///< the best result found, kept or not
  UntangleResult untangle;   ///< what step 1 did in the last pass
  double max_min_before = 0; ///< step 2 of the last pass: smallest scaled Jacobian of its frames before it
  double max_min_after = 0;  ///< and after it
  /// What the stretch limit did in the pass whose result was kept (see above).
  StepTwoStretch stretch = StepTwoStretch::within_limit;
  int passes = 0;            ///< passes of steps 1 and 2 run (0 when nothing could move)
  std::size_t num_movable = 0;  ///< free plus sliding vertices
  /// Hexes no move of the movable vertices can make valid: a corner frame at det <= 0 whose determinant
  /// no move changes (all its points fixed, or flat against a fixed or sliding planar boundary).
  std::size_t num_stuck_hexes = 0;
  int evaluations = 0;          ///< energy evaluations, both steps, all passes
  /// Sliding vertices put back onto the boundary surface as it was (see below), the whole way or half way;
  /// how far off it the sliding had taken them at most, and how far off some still are where putting them
  /// back cost quality (in the mesh's units; 0 when nothing slid off, and when the input was kept).
  std::size_t num_projected = 0;
  double max_off_surface = 0.0;
  double max_left_off_surface = 0.0;
};

/// Smooths the region in place as described above. Throws std::invalid_argument when a position of the
/// region is not finite, max_stretch is below 1, or two hexes at a quad of a region hex are oriented
/// inconsistently (hexes_oriented_alike; nothing is changed then).
SmoothResult smooth_region(HexMesh& mesh, const SmoothingRegion& region, const SmoothOptions& options = {});

}  // namespace hexdual
