// Face Shrink (FS; paper, section 3.1): shrinks an interior quad F between hexes H and K by pulling away four
// new vertices: F is replaced by a smaller copy F* = (a*,b*,c*,d*) between the shrunk hexes H' and K', and
// a ring of 4 new hexes, one per edge of F, fills the space between. In the dual, two sheets are pushed
// through each other across F's dual 1-cell: 4 new dual vertices, no new sheet. Combinatorially it is the
// (2,0)-(0,2) flip. Delta (+4 vertices, +12 edges, +12 quads, +4 hexes).
//
// Preconditions: F is live and interior, H and K are distinct, share no quad but F and no vertex outside F.
// Placement: a* = the midpoint of a and F's centroid (the inner quad at half the size, in F's plane).
// Geometry: FS takes one hex from each edge of F, so an edge of F with 3 hexes is left with 2, which share
// both faces there and cannot both be valid; and a corner u of F where a quad already spans the edges from u
// to H's and K's corners above and below it (an earlier FS's cap) ends with two quads on one corner. Neither
// has a valid geometry (face_shrink_obstacle.h finds both; docs/smoothing.md); at every other place tried,
// smoothing (geometry/smooth.h) made FS valid.
//
// Inverse (FS^-1), on an inner quad F* between H' and K' ringed as FS leaves it: each edge of F* has exactly
// three hexes around it (H', K' and one ring hex), the four ring hexes are distinct, each vertex of F* has
// exactly 4 edges and 4 hexes, and each ring hex has the faces FS gives it. The ring and F* go, F comes back.
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// Throws OperationError when face_shrink(mesh, f) would be refused; changes nothing.
void check_face_shrink(const HexMesh& mesh, QuadHandle f);
/// Applies FS to f. created_hexes = {H', K', 4 ring hexes}; replaced_hexes = {(H, H'), (K, K')};
/// created_quads starts with F*. All-or-nothing.
TopologyChange face_shrink(HexMesh& mesh, QuadHandle f);

/// Throws OperationError when face_shrink_inverse(mesh, inner) would be refused; changes nothing.
void check_face_shrink_inverse(const HexMesh& mesh, QuadHandle inner);
/// Undoes a face shrink whose inner quad is `inner`. created_hexes = {H, K}, replaced_hexes = {(H', H),
/// (K', K)}, created_quads = {F}.
TopologyChange face_shrink_inverse(HexMesh& mesh, QuadHandle inner);

}  // namespace hexdual
