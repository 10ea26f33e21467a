// dice_sheet: splits a sheet (a dual surface) into parallel sheets, refining the mesh across it (sheet
// dicing, as in Melander, Tautges and Benzley's dicer), evenly or graded (a boundary layer).
//
// The sheet is the class of the given edge (edges linked by "opposite edge in a quad"). Each of its edges
// is cut into `parts` pieces; each quad with sheet edges becomes a grid of quads (parts x 1 beside the
// sheet, parts x parts where the sheet crosses itself) and each hex with sheet edges a grid of hexes along
// each of its directions that belong to the sheet, so a hex the sheet passes once becomes `parts` hexes.
// Nothing else changes: the quads and hexes without sheet edges, and every existing vertex, keep their
// handles and places. Where the sheet does not cross itself the counts change by (parts - 1) times
// (sheet edges) vertices, (sheet edges + side quads) edges, (side quads + sheet hexes) quads and
// (sheet hexes) hexes, and a two-sided sheet becomes `parts` sheets like it (the chords inside it are
// copied as well; the chords across it get longer). A one-sided sheet (a Moebius band) becomes
// ceil(parts / 2) sheets: the pieces on either side of its middle are one sheet, as a band cut lengthwise
// is one band. It works in every state the kernel holds (the two hexes of an atomic pillow, two quads on
// one set of vertices): pieces belong to the entity they refine, never to a vertex set.
//
// Placement: the new vertices divide each edge evenly, or by the given relative thicknesses of the new
// sheets, counted across the sheet in the direction of the given edge, from its first vertex to its
// second, and carried to every sheet edge through the quads beside the sheet (opposite edges of a quad
// run the same way); inside a quad or hex they are at the bilinear or trilinear image of that grid, so a
// hex that is valid and not too distorted gives valid pieces. With DiceOptions::curved_boundary the new
// vertices on the boundary go on curves through it instead (see DiceOptions).
// Labels: pieces keep their hex's or quad's label; a new vertex on the boundary takes the vertex label
// that all corners of the boundary edge or quad it lies in share (a node set of a face stays whole), one
// inside the mesh none. (So a node set on the two faces of a plate one hex thick also gains the new
// vertices on the plate's rim: a node set says nothing about the faces between its vertices.)
// replaced_hexes pairs each hex with its first piece, so that its element number carries over, and
// replaced_quads each quad with its first piece (carry_quad_labels reads them; every piece has the label).
//
// Preconditions: the edge is live; 2 <= parts <= 1000 (the number of thicknesses), each thickness finite
// and > 0; thicknesses that are not symmetric need a two-sided sheet (one whose direction across does not
// come back to an edge reversed, as on a Moebius band); every hex with sheet edges has 8 distinct corners
// and its faces share its 12 edges (a hex whose two faces hold different edges on one pair of corners
// cannot be cut consistently; only an unchecked builder makes either); no hex becomes more than 1000
// pieces (where the sheet crosses itself a hex becomes parts^2 or parts^3); and the result stays within
// the kernel's handles. Its inverse, for a two-sided sheet whose result extract_sheet accepts (not an
// atomic pillow's: extracting a piece would leave two quads on one set of vertices), is extracting
// parts - 1 of the new sheets; in every case, the journal's undo.
#pragma once

#include <span>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// The most pieces dice_sheet cuts an edge into.
inline constexpr int max_dice_parts = 1000;

struct DiceOptions {
  /// Put the new vertices of boundary sheet edges on curves through the boundary (as refine_uniformly's
  /// curved_boundary: PN-triangle cubics on smooth parts, Catmull-Rom cubics along creases), at the edge's
  /// fractions of the curve's parameter, and those inside quads and hexes the sheet crosses twice or three
  /// times by transfinite interpolation of the points around them. Pieces the curves invert while the
  /// straight placement leaves them valid (a thin layer at a concave wall) get their new vertices pulled
  /// back towards the straight places. Reading the boundary costs O(boundary quads) more.
  bool curved_boundary = false;
  /// Boundary edges whose two quads' normals differ by more than this are creases. 0 < angle < 180 when
  /// curved_boundary is set, else refused (feature-angle-in-range).
  double feature_angle_degrees = 30.0;
};

/// Throws OperationError when dice_sheet(mesh, edge, parts, options) would be refused; changes nothing.
void check_dice_sheet(const HexMesh& mesh, EdgeHandle edge, int parts, const DiceOptions& options = {});
/// Dices the sheet through `edge` into `parts` sheets of equal thickness. All-or-nothing.
TopologyChange dice_sheet(HexMesh& mesh, EdgeHandle edge, int parts, const DiceOptions& options = {});

/// Whether the thicknesses read the same from either side (then the direction across the sheet does not
/// matter, and a one-sided sheet can be diced).
[[nodiscard]] bool dice_thicknesses_symmetric(std::span<const double> thicknesses);
/// Throws OperationError when dice_sheet(mesh, edge, thicknesses) would be refused; changes nothing.
void check_dice_sheet(const HexMesh& mesh, EdgeHandle edge, std::span<const double> thicknesses,
                      const DiceOptions& options = {});
/// Dices the sheet through `edge` into one sheet per thickness, in order from the first vertex of `edge`
/// across the sheet, each as thick as its share of their sum. All-or-nothing.
TopologyChange dice_sheet(HexMesh& mesh, EdgeHandle edge, std::span<const double> thicknesses,
                          const DiceOptions& options = {});

}  // namespace hexdual
