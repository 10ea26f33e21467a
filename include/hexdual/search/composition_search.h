// Composition search: the shortest sequence of dual operations turning mesh A into mesh B, boundary fixed.
//
// A bidirectional breadth-first search, a layer at a time from whichever end has the smaller frontier,
// over the moves of search/moves.h. States are deduplicated by their exact canonical form with the boundary
// fixed (search/canonical_form.h, boundary labels by position), so two states are merged only when they
// are isomorphic with the boundary fixed. A state s at depth d from one end is dropped when d plus the
// count bound to the other end exceeds max_depth. The bound: Q - 3H is invariant, E - V changes by 2 * (the
// change in H) under every operation, so only the vertex and hex counts carry information; with a net APs,
// f net FSs and OC vertex changes r, the change in H is 2a + 4f and in V 4a + 4f + r, and at least
// |a| + |f| + ceil(|r| / (largest OC vertex change)) operations are needed (minimised over f).
//
// Exhaustive: when no sequence is found, none of max_depth or fewer operations of the set exists (given
// that the set is closed under inverses, which makes the backward search from B the same move generator;
// each backward step of a returned path is re-derived forward and checked, see below). The first meeting of
// the two trees is a shortest sequence.
//
// Reconstruction: the forward half is the moves themselves; for the backward half, from the current
// forward mesh the search finds a legal move whose result has the canonical form of the next state on the
// path back to B. The returned moves replay from A as given (same handles), and the result is verified
// isomorphic to B with the boundary fixed (find_isomorphism_fixing_boundary) before it is returned.
#pragma once

#include <cstddef>
#include <functional>
#include <chrono>
#include <optional>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/search/moves.h"

namespace hexdual {

struct SearchProgress {
  int forward_depth = 0;   ///< layers expanded from A
  int backward_depth = 0;  ///< layers expanded from B
  std::size_t states = 0;  ///< distinct states kept, both ends
  std::size_t moves = 0;   ///< moves generated and applied
  double fraction = 0;     ///< (forward_depth + backward_depth) / max_depth, within a layer interpolated
};

struct CompositionSearchOptions {
  OperationSet operations;
  int max_depth = 8;
  double tolerance = 1e-9;                 ///< for pairing boundary vertices by position
  std::size_t max_states = 3'000'000;      ///< a memory guard: throws std::length_error beyond it
  /// Called after each state expanded and, within one, after a move once `progress_interval` has passed
  /// since the last call (an expansion on a big mesh can take minutes): where a caller can stop the search
  /// by throwing, e.g. on Ctrl-C. Nothing has changed then but the search's own state.
  std::function<void(const SearchProgress&)> progress;
  std::chrono::milliseconds progress_interval{50};
};

struct CompositionResult {
  bool found = false;
  std::vector<Move> moves;       ///< replayable on A as given
  int exhausted_depth = 0;       ///< no sequence of this many or fewer operations exists (when !found)
  std::size_t forward_states = 0;
  std::size_t backward_states = 0;
  std::size_t moves_applied = 0;
  std::size_t pruned = 0;        ///< states dropped by the count bound
  double seconds = 0;
};

/// The lower bound above on the number of operations from counts (V, H) to counts (V', H'), or nullopt
/// when no sequence of the set can change the counts so.
[[nodiscard]] std::optional<int> count_lower_bound(long vertices_from, long hexes_from, long vertices_to,
                                                   long hexes_to, const OperationSet& set);

/// Searches for the shortest composition from a to b. Throws std::invalid_argument when the boundaries of a
/// and b do not pair (not the same boundary), std::length_error when max_states is exceeded.
[[nodiscard]] CompositionResult find_composition(const HexMesh& a, const HexMesh& b,
                                                 const CompositionSearchOptions& options = {});

/// Replays `moves` on a copy of `a` (throws OperationError if one is not legal there).
[[nodiscard]] HexMesh replay(const HexMesh& a, const std::vector<Move>& moves);

}  // namespace hexdual
