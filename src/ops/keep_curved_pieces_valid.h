// keep_curved_pieces_valid: after an edit put its new boundary vertices on curves (refine_uniformly and
// dice_sheet with curved_boundary), moves those of a piece the curves invert back towards their straight
// places, so that a boundary layer thinner than a curve's bulge (a concave wall) does not fold.
#pragma once

#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// The mesh's positions are the curved placement, `curved` (by vertex index); `straight` is the placement
/// without curves. Of the hexes `suspects`, each that is inverted while the straight placement leaves it
/// valid has its vertices with `movable` set go half way back towards their straight places, once per
/// round, again for the pieces that are still or newly inverted, up to 6 times; then all the way, until no
/// such piece is left (each vertex goes all the way at most once, so this ends). The vectors cover every
/// vertex index of the mesh.
void keep_curved_pieces_valid(HexMesh& mesh, std::vector<HexHandle> suspects, const std::vector<Vec3>& curved,
                              const std::vector<Vec3>& straight, const std::vector<char>& movable);

}  // namespace hexdual
