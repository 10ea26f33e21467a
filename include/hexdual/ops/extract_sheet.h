// extract_sheet: removes a sheet (a dual surface) by collapsing every one of its edges; the inverse of a
// pillow (ops/pillow.h), and of an atomic pillow.
//
// The sheet is the class of the given edge (edges linked by "opposite edge in a quad"). Each of its edges
// (v, w) shrinks to a point: the vertices its edges join merge into one (a class of them). It sits at the
// mean position of those members on the most constrained part of the boundary (a corner over a rim, a rim
// over a face, a face over the inside; see boundary rank in docs/pillow.md), so that the boundary keeps
// its shape, and takes their vertex label. The sheet's hexes vanish, the two faces of each that carry none
// of its edges (its caps) merge into one quad, the two other edges of each of its side quads merge into one
// edge, and every other hex whose corners or faces change is re-created on the merged entities
// (replaced_hexes pairs them). A merged quad takes a label of the quads it merges, a boundary one's first.
//
// Preconditions: the edge is live; the sheet does not cross itself (each of its hexes has exactly 4 of its
// edges, each of its quads 2); its edges form no cycle; no edge, quad or hex outside it would collapse (two
// of its vertices in one class); no two merged edges or quads, and no merged one and an existing one, land
// on the same vertices; every merged quad keeps one or two hexes, every merged edge a quad (the sheet is not
// the mesh's whole thickness there); and around every merged vertex the mesh stays a manifold cell complex
// (its hexes a ball or half-ball around it, one fan or cycle around each of its edges, every two of them
// meeting in one cell). All of it is checked on the plan, before any edit.
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// Throws OperationError when extract_sheet(mesh, edge) would be refused; changes nothing.
void check_extract_sheet(const HexMesh& mesh, EdgeHandle edge);
/// Extracts the sheet through `edge`. All-or-nothing.
TopologyChange extract_sheet(HexMesh& mesh, EdgeHandle edge);

}  // namespace hexdual
