// sheet_edges: the edges of one sheet (a dual surface), found from one of its edges in the kernel as it is.
//
// A sheet is a class of edges linked by "opposite edge in a quad" (paper, section 2.1). The dual
// (dual/hex_dual.h) holds every sheet at once, with its surface topology; an operation that works on one
// sheet of the mesh as it is now (extract_sheet, dice_sheet) finds it with this search, which costs the
// size of the sheet and works in every state the kernel holds (no vertex look-up).
#pragma once

#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

/// The edges of the sheet through the live edge `e`, `e` first, each once, in the order a search from `e`
/// meets them.
[[nodiscard]] std::vector<EdgeHandle> sheet_edges(const HexTopology& topology, EdgeHandle e);

}  // namespace hexdual
