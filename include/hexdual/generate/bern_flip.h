// Both sides of each of Bern, Eppstein and Erickson's six flips, built from the boundary of the 4-cube.
//
// The boundary of [0,1]^4 is 8 cubes, the facets x_i = 0 and x_i = 1. A flip splits them into two 3-balls
// that share their boundary. The side named "pq" is the set of facets in which p axes have neither facet,
// q axes have both and the other 4 - p - q axes have one, so it has 4 - p + q hexes; its complement is "qp".
// (This matches the hex counts of the table in docs/bern-flips.md and the files in bern-flips-convex/; the
// prose there, "p axes have both facets in A", has the roles of p and q the other way round.)
// Names: "30" (1 hex) / "03" (7), "20" (2) / "02" (6), "10" (3) / "01" (5), "21" (3) / "12" (5),
// "11a" / "11b" (4 each), "00a" / "00b" (4 each).
//
// Axis rule. Axis 4 is split in every flip and x_4 = 1 is the outer cube of the Schlegel diagram. The
// "outer side", the one holding facet x_4 = 1, is 30, 20, 10, 21, 11b or 00b; for axes 1..3 it holds
//   30: neither, neither, neither      20: neither, neither, x_3 = 1     10: neither, x_2 = 1, x_3 = 1
//   21: neither, neither, both         11b: neither, both, x_3 = 1       00b: x_1 = 1, x_2 = 1, x_3 = 1
// and the other side holds the rest: 11a = {x_1 = 0, x_1 = 1, x_3 = 0, x_4 = 0}, 00a = {x_i = 0 for all i}.
//
// Geometry. The two sides of a flip are complementary, so one of them always holds the outer facet, and the
// plain Schlegel diagram (1 + x_4)(2x - 1) cannot embed both: the outer side would fill the outside. Both
// sides must fill the one region their common boundary bounds. So each coordinate k = 1..3 follows the role
// of axis k in the outer side, making the outer facet a hex inside that region:
//   neither: (1 + x_4)(2x_k - 1)  (the Schlegel nesting: outer +-2, inner +-1)
//   both:    (2 - x_4)(2x_k - 1)  (nesting reversed: outer +-1, inner +-2)
//   x_k = 1: (2x_k - 1) + 1/2 - x_4  (same size, shifted: outer at -1.5, 0.5, inner at -0.5, 1.5)
// These are exactly the coordinates of bern-flips-convex/, where every hex is convex. For "30"/"03" it is
// the plain Schlegel diagram and "30" is the outer cube [-2,2]^3 as a hex.
//
// Numbering, as in those files: a side creates only the 4-cube vertices its hexes use (16, 15, 14, 12 or
// 8), in the order of 8 x_1 + 4 x_2 + 2 x_3 + (1 - x_4); for 00a and 00b, each side lacks the other's
// interior vertex, so the two have 15 each and share 14. Hexes come in the order of their facets by axis
// (x_i = 0 before x_i = 1). Facet x_i = c has corners in VTK order along its free axes (u, v, w), lowest axis
// first and axis 4 running from the outer cube inward, u and v swapped when that orientation would be
// negative, so every corner Jacobian is positive. Vertex for vertex and corner for corner this reproduces
// the files, so the vN and Hk of the compositions in docs/bern-flips.md are handles N-1 and k here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// The 12 side names: "30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a", "00b".
[[nodiscard]] std::vector<std::string> bern_flip_side_names();

/// The side across the flip from `name` ("30" -> "03", "11a" -> "11b", ...).
/// Throws std::invalid_argument, listing the valid names, for an unknown name.
[[nodiscard]] std::string_view bern_flip_other_side(std::string_view name);

/// The hexes of side `name`, with the coordinates above; the topology comes from build_hex_mesh.
/// Throws std::invalid_argument, listing the valid names, for an unknown name.
[[nodiscard]] HexMesh make_bern_flip_side(std::string_view name);

}  // namespace hexdual
