// Atomic Pillow (AP; paper, section 3.1): inserts a new sheet, a small sphere around the middle of a quad's
// dual 1-cell. Quad Q = (a,b,c,d) is pulled apart into two quads Q1, Q2 on the same 4 vertices and 4 edges,
// and the void between them is filled by two new hexes P1 (on Q1) and P2 (on Q2) on the 8 vertices
// {a,b,c,d,a',b',c',d'}, sharing 5 new quads: (a',b',c',d') and the sides (a,b,b',a'), ...
// Delta (+4 vertices, +8 edges, +6 quads, +2 hexes). The result is never a cell complex on its own.
//
// Preconditions: Q is live and is a face of at least one hex (interior or boundary).
// Placement: a' is a pulled halfway toward Q's centroid, then lifted by a quarter of Q's mean edge length
// along the outward normal of Q's first hex (into the second hex, or out of the mesh on the boundary).
// No placement gives both pillow hexes positive volume (docs/operations.md).
// Labels: P1 and P2 take the label of the hex they bulge into (the second), on the boundary the first's.
//
// Inverse (AP^-1): removes a pillow: two hexes that share 5 quads, whose sixth quads lie on the same
// vertices and edges, and whose inner 4 vertices are used by nothing else. The surviving quad keeps both
// outer hexes; the pillow's hexes, 5 shared quads, 8 edges and 4 inner vertices are deleted.
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// Throws OperationError when atomic_pillow(mesh, q) would be refused; changes nothing.
void check_atomic_pillow(const HexMesh& mesh, QuadHandle q);
/// Applies AP to q. Q1 is q itself (it keeps its first hex); Q2 is new and takes the second hex, if any.
/// created_hexes = {P1, P2}; created_quads = {Q2, top, 4 sides}. All-or-nothing.
TopologyChange atomic_pillow(HexMesh& mesh, QuadHandle q);

/// Throws OperationError when atomic_pillow_inverse(mesh, h) would be refused; changes nothing.
void check_atomic_pillow_inverse(const HexMesh& mesh, HexHandle pillow_hex);
/// Removes the pillow that `pillow_hex` (either of its two hexes) belongs to. All-or-nothing.
TopologyChange atomic_pillow_inverse(HexMesh& mesh, HexHandle pillow_hex);

}  // namespace hexdual
