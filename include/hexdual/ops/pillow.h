// pillow: the traditional pillow (paper, section 3.2; Mitchell and Tautges): a new sheet around a set of
// hexes, inserted along the set's boundary surface.
//
// The shrink set S is a list of hexes; its surface F is the set's faces toward hexes outside it and, with
// PillowSurface::with_boundary, also its faces on the mesh boundary. Each hex of S is shrunk away from F:
// every vertex v of F gets a copy v' inside the set (one for each group of the set's hexes at v that meet
// through faces), the hexes of S use the copies, and each quad f = (a,b,c,d) of F gets a new hex
// (a,b,c,d,a',b',c',d') between f and its copy f'. The new hexes form new sheets, one per piece of F connected
// through edges where one group has both faces (pieces meeting where groups have separate copies are
// separate sheets); the one-hex set is Bern's (3,0)-(0,3) flip. Without with_boundary, where S reaches the
// mesh boundary the new sheet ends on it, and the copy of a boundary vertex whose group has a face on the
// boundary there stays on the boundary; with it, no hex of S keeps
// a face on the boundary (a boundary pillow: each hex with two faces on the boundary gets a new layer).
// Delta: +copies vertices, +|F| hexes.
//
// Preconditions: the hexes are live and listed once; F is not empty; at each vertex v of F, each group of
// the set's hexes there forms a disk around v (a sector of the ball around it: Euler characteristic 1),
// else the new sheet would pinch at v; and without with_boundary, such a group meets the mesh boundary in
// at most one strip of faces at v, else the sheet would pinch where it ends on the boundary.
// Placement: v' is a quarter of the group's mean edge length at v from v, along the mean unit normal of the
// group's faces in F at v, into the set; a copy that stays on the boundary (without with_boundary) goes a
// quarter of the way along the group's boundary edges at v that leave F, or else along that normal laid into
// its boundary faces' plane. The pillow hexes are then valid for a box-shaped set. Where two of the group's
// faces at v face opposite ways no copy can be valid; smoothing around the change (geometry/smooth.h) then
// makes them valid (a test does so for random sets).
// Labels: the re-created hexes of S and the pillow hexes take the label of their hex of S; F's quads keep
// theirs, a rebuilt face of S takes its old quad's label, and a new boundary side face the label of the
// face of S it borders. A copy that stays on the boundary keeps its vertex's label (a node set on the
// boundary); one inside the mesh has none.
//
// Its inverse is extract_sheet on the new sheet (ops/extract_sheet.h), or the journal's undo.
#pragma once

#include <span>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

enum class PillowSurface {
  toward_other_hexes,  ///< only the set's faces shared with hexes outside it
  with_boundary,       ///< those and the set's faces on the mesh boundary
};

/// Throws OperationError when pillow(mesh, hexes, surface) would be refused; changes nothing.
void check_pillow(const HexMesh& mesh, std::span<const HexHandle> hexes,
                  PillowSurface surface = PillowSurface::toward_other_hexes);
/// Inserts the pillow. created_hexes lists the re-created hexes of S first (each also in replaced_hexes),
/// then the pillow hexes in the order of F. All-or-nothing.
TopologyChange pillow(HexMesh& mesh, std::span<const HexHandle> hexes,
                      PillowSurface surface = PillowSurface::toward_other_hexes);

}  // namespace hexdual
