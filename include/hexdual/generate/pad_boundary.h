// pad_boundary: a mesh with one more layer of hexes around it (a pillow of the whole boundary).
//
// Every boundary quad (a,b,c,d) gets a hex (a,b,c,d,a',b',c',d'), where a' is a moved out along the mean
// outward normal of its boundary quads by `thickness` times the mean boundary edge length. The original
// hexes keep their handles (they come first) and become interior: this is how the tests put a flip's
// configuration inside a bigger mesh, and how a mesher pillows a boundary so that no hex has two faces
// on it.
#pragma once

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// Throws std::invalid_argument unless the mesh is a cell complex (every hex its own 8 vertices, no two
/// quads on one vertex set) and thickness > 0.
[[nodiscard]] HexMesh pad_boundary(const HexMesh& mesh, double thickness = 0.5);

}  // namespace hexdual
