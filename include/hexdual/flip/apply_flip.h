// Applying a flip at a place: the recipe's dual operations run in the mesh itself, one by one.
//
// The recipe names its entities on the side as make_bern_flip_side builds it (flip_recipe.h). apply_flip
// runs it there and, in lockstep, in the mesh: before each step it finds an isomorphism, with the place's
// boundary fixed, from that canonical copy onto the place's hexes in the mesh (topology/isomorphism.h), and
// applies the step to the images of its entities. Operations are defined by topology alone, so the two
// runs stay isomorphic, and the place ends up holding the other side of the flip; this is checked against
// the other side built from the 4-cube before apply_flip returns. Nothing outside the place changes: its
// vertices keep their handles and positions, its hexes their corners (an open-collapse next to the place
// keeps the original entities on the outer side; see OpenCollapsePatch::keep_side).
//
// Geometry: the vertices inside the place are put where the other side's convex coordinates
// (make_bern_flip_side's) map them: an affine fit of that side's boundary onto the place's boundary, plus the
// inverse-distance-weighted residual of the fit at the boundary vertices. Smoothing (geometry layer) can
// improve it further.
//
// The place must be one that find_flip_places gives for the mesh as it is, hex for hex and vertex for vertex:
// a place with a dead entity is refused ("place-exists"), and one from another mesh, from before an edit or
// among the refused places ("place-valid", with the reason), before anything changes.
//
// All-or-nothing: a step that fails, or a result that is not the other side, leaves the mesh unchanged and
// throws OperationError("flip", ...) naming the step.
#pragma once

#include <string>
#include <vector>

#include "hexdual/flip/flip_place.h"
#include "hexdual/flip/flip_recipe.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

struct FlipResult {
  /// Net change: what exists now and did not before, and what existed before and is gone. Hexes next to
  /// the place that an open-collapse re-created are in neither hex list, but in replaced_hexes (the hex
  /// before the flip and its live successor, on the same corners). The place's hexes are replaced by the
  /// other side's, which are new: they are in no pair, even where a step re-created one of them.
  TopologyChange change;
  std::vector<HexHandle> hexes;            ///< the hexes of the other side, where the place was
  std::vector<std::string> steps;          ///< each step as run in the mesh, with its ids ("oc quad:12 quad:40")
};

/// Runs `recipe` (which must start from place.side) at `place`.
FlipResult apply_flip(HexMesh& mesh, const FlipPlace& place, const FlipRecipe& recipe);
/// Runs the library's recipe for place.side (builtin_flip_recipe); throws OperationError("flip",
/// "recipe-known") when there is none.
FlipResult apply_flip(HexMesh& mesh, const FlipPlace& place);

}  // namespace hexdual
