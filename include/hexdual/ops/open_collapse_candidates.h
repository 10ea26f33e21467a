// open_collapse_candidates: the patches a patch open-collapse could be tried on, for the search's moves
// and for deriving a recipe's way back.
//
// A 2+2 patch keeps two adjacent quads A = {a1, a2} and merges two others B = {b1, b2} into them: b1 lies
// on an edge e of a1 and the reflection across e takes b1 onto a1; b2 is adjacent to b1 across the side the
// reflection takes to the edge a1 shares with a2. These are candidates only, every such pair of groups once:
// check_open_collapse_patch decides which are legal. The inverse of a 2+2 patch OC is again one (on the kept
// quads and their copies), so the list also holds every way back of one.
#pragma once

#include <vector>

#include "hexdual/ops/open_collapse.h"
#include "hexdual/topology/hex_topology.h"

namespace hexdual {

/// Whether quads a and b are faces of a common hex (then no OC takes them).
[[nodiscard]] bool quads_share_a_hex(const HexTopology& t, QuadHandle a, QuadHandle b);

/// Every 2+2 patch candidate of `t` (path left empty: derived), in a deterministic order.
[[nodiscard]] std::vector<OpenCollapsePatch> two_by_two_patch_candidates(const HexTopology& t);

}  // namespace hexdual
