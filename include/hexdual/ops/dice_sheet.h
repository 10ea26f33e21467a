// dice_sheet: splits a sheet (a dual surface) into `parts` parallel sheets, refining the mesh across it
// (sheet dicing, as in Melander, Tautges and Benzley's dicer).
//
// The sheet is the class of the given edge (edges linked by "opposite edge in a quad"). Each of its edges
// is cut into `parts` equal pieces; each quad with sheet edges becomes a grid of quads (parts x 1 beside
// the sheet, parts x parts where the sheet crosses itself) and each hex with sheet edges a grid of hexes
// along each of its directions that belong to the sheet, so a hex the sheet passes once becomes `parts`
// hexes. Nothing else changes: the quads and hexes without sheet edges, and every existing vertex, keep
// their handles and places. Where the sheet does not cross itself the counts change by (parts - 1) times
// (sheet edges) vertices, (sheet edges + side quads) edges, (side quads + sheet hexes) quads and
// (sheet hexes) hexes, and the dual gains parts - 1 sheets (the chords inside the sheet are copied as well;
// the chords across it get longer). It works in every state the kernel holds (the two hexes of an atomic
// pillow, two quads on one set of vertices): pieces belong to the entity they refine, never to a vertex set.
//
// Placement: the new vertices divide each edge evenly and lie at the bilinear (in a quad) or trilinear
// (in a hex) image of the even grid, so a hex that is valid and not too distorted gives valid pieces.
// Labels: pieces keep their hex's or quad's label; a new vertex takes the vertex label that all corners of
// the edge, quad or hex it lies in share (a node set), else none. replaced_hexes pairs each hex with its
// first piece and replaced_quads each quad with its first piece, so that element numbers carry over.
//
// Preconditions: the edge is live; 2 <= parts <= 1000; every hex with sheet edges has 8 distinct corners and
// its faces share its 12 edges (a hex whose two faces hold different edges on one pair of corners cannot be
// cut consistently); and the result stays within the kernel's handles. Its inverse is extracting
// parts - 1 of the new sheets (extract_sheet.h), or the journal's undo.
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// The most pieces dice_sheet cuts an edge into.
inline constexpr int max_dice_parts = 1000;

/// Throws OperationError when dice_sheet(mesh, edge, parts) would be refused; changes nothing.
void check_dice_sheet(const HexMesh& mesh, EdgeHandle edge, int parts);
/// Dices the sheet through `edge` into `parts` sheets. All-or-nothing.
TopologyChange dice_sheet(HexMesh& mesh, EdgeHandle edge, int parts);

}  // namespace hexdual
