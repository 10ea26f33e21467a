// extract_sheet: removes a sheet (a dual surface) by collapsing every one of its edges; the inverse of a
// pillow (ops/pillow.h), and of an atomic pillow.
//
// The sheet is the class of the given edge (edges linked by "opposite edge in a quad"). Each of its edges
// (v, w) shrinks to a point: the vertices its edges join merge into one (a class of them), which sits at their
// mean position, or at the mean of those on the boundary if some are (so that a sheet ending on a flat
// boundary leaves it flat). The sheet's hexes vanish, the two faces of each that carry none of its edges
// (its caps) merge into one quad, the two other edges of each of its side quads merge into one edge, and
// every other hex on a merged vertex is re-created on the merged vertices (replaced_hexes pairs them).
// A merged quad takes the label of one of the quads it merges (carry_quad_labels).
//
// Preconditions: the edge is live; the sheet does not cross itself (each of its hexes has exactly 4 of its
// edges, each of its quads 2); its edges form no cycle; no entity outside it would collapse (an edge, quad
// or hex with two vertices of one class); nothing would be merged that is not meant to (two entities landing
// on the same vertices, or an edge or quad landing on one that exists); and every merged quad keeps one or two
// hexes, every merged edge a quad (the sheet is not the whole thickness of the mesh there).
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// Throws OperationError when extract_sheet(mesh, edge) would be refused; changes nothing.
void check_extract_sheet(const HexMesh& mesh, EdgeHandle edge);
/// Extracts the sheet through `edge`. All-or-nothing.
TopologyChange extract_sheet(HexMesh& mesh, EdgeHandle edge);

}  // namespace hexdual
