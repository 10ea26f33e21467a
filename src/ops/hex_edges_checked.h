// hex_edges_checked: the 12 edges of a hex, read from its faces and checked to be well defined, for the
// operations that cut a hex into a grid of pieces (dice_sheet, refine_uniformly).
//
// The kernel keeps a hex's corners and faces, not its edges; an edge of the reference hex is the side that
// the two faces at it have between its two corners. Cutting needs that side to be one kernel edge in both
// faces (else the faces' pieces do not meet) and the 8 corners to be distinct (else the reference frame is
// ambiguous): states the kernel can hold but no operation makes.
#pragma once

#include <array>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

/// The side of quad q joining a and b; invalid when none does.
[[nodiscard]] EdgeHandle side_joining(const HexTopology& t, QuadHandle q, VertexHandle a, VertexHandle b);

/// The edges of h in the order of reference_hex::edge_corners. Throws OperationError(operation,
/// "distinct-corners") when a vertex is at two corners of h, and OperationError(operation,
/// "hex-faces-share-edges") when the two faces at an edge of h do not have one kernel edge there.
[[nodiscard]] std::array<EdgeHandle, 12> hex_edges_checked(const HexTopology& t, HexHandle h, const char* operation);

}  // namespace hexdual
