// Open-Collapse (OC), Tautges, Knoop & Rickmeyer, sections 3.1 and 4.3: pull a disc of quads apart along
// the entities inside it (open), then in each copy fold one half of the disc onto the other (collapse).
//
// The patch is two groups of quads, `kept` (A) and `merged` (B), each a disc, whose union is a disc, split
// by the path of edges the two groups share; the path runs from the patch's rim to its rim. Open: the
// edges and vertices inside the patch (not on its rim) and the patch's quads are duplicated, one copy per
// side of the patch. Collapse: in each copy, every entity of B is merged into its image in A under the
// reflection across the path (vertices, edges, quads; no cascading merges). The patch's rim is shared by
// both copies, so a rim entity of B is merged once. See docs/open-collapse.md for worked examples.
//
// Preconditions (each refused with OperationError("open-collapse", code, ...), the mesh unchanged):
//   quad-exists, edge-exists, hex-exists           the handles are live (as every operation names them)
//   empty-group, quad-repeated                     the groups non-empty and disjoint
//   patch-not-a-disc, group-not-a-disc             A + B, A and B are discs (manifold, connected, chi = 1)
//   path-mismatch, path-not-rim-to-rim             the given path is the set of edges A and B share, a
//                                                  simple path whose two ends (only) are on the rim
//   groups-not-equivalent                          the reflection across the path maps B onto A
//   quad-on-no-hex, cut-not-two-sided              the hexes at the split entities fall into exactly two
//                                                  sides, every patch quad having one hex on each side
//                                                  (the outside stands in for a boundary quad's missing hex)
//   quads-share-a-hex                              a merged pair of quads has no hex in common
//   both-on-boundary, boundary-merge               no two boundary quads, edges or vertices are merged
//   dangling-entity                                nothing without a hex hangs on a changed entity
//   degenerate-result                              every new edge, quad and hex has distinct vertices, and
//                                                  no quad ends up on more than two hexes
// Two-quad form only: same-quad, no-shared-edge, quads-share-all-edges, shared-edges-not-consecutive.
//
// Geometry: a merged vertex goes to the midpoint of the pair, or stays where the pair's boundary vertex is.
// A split vertex's two copies move by +-1/4 of the mean offset from its patch quads' centres to the centres
// of their hexes on the new side (a boundary vertex's original stays). No NaN: nothing is normalised.
//
// created_vertices are the copies of the split vertices (the vertices inside the path), in the order of the
// split vertices' handles.
// Every hex that contains a changed entity is re-created (new handle, same label): the TopologyChange lists
// it as deleted and created, and pairs the two in replaced_hexes; modified_hexes stays empty. Hexes
// elsewhere keep their handles.
#pragma once

#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// A patch for the general Open-Collapse: the two groups of quads and, optionally, the splitting path.
struct OpenCollapsePatch {
  std::vector<QuadHandle> kept;    ///< group A: its entities survive (Q1 in the two-quad form)
  std::vector<QuadHandle> merged;  ///< group B: merged into A by the reflection across the path (Q2)
  std::vector<EdgeHandle> path;    ///< the edges A and B share, in any order; empty: derived from A and B
  /// Optional: a hex on the side of the patch that keeps the original entities (the other side gets the
  /// copies and its hexes are re-created). Ignored when the patch touches the boundary: then the outside's
  /// side keeps them. Default: the side of the first hex of kept.front(). A flip run inside a bigger mesh
  /// names a hex outside the flip's region here, so that nothing outside the region changes handle.
  HexHandle keep_side;
};

/// The patch of the two-quad form: kept = {q1}, merged = {q2}, path = the k = 1, 2 or 3 consecutive edges
/// they share. Throws OperationError (quad-exists, same-quad, no-shared-edge, quads-share-all-edges,
/// shared-edges-not-consecutive, quads-share-a-hex, both-on-boundary).
[[nodiscard]] OpenCollapsePatch open_collapse_two_quad_patch(const HexMesh& mesh, QuadHandle q1, QuadHandle q2);

/// Throws OperationError when open_collapse_patch(mesh, patch) would refuse; otherwise does nothing.
void check_open_collapse_patch(const HexMesh& mesh, const OpenCollapsePatch& patch);

/// The general OC of section 4.3 on `patch`. Vertices change by |inner path vertices| - |rim vertices of
/// the merged group off the path|, edges by |path| - |rim edges of the merged group|; quads and hexes
/// never change in number (docs/open-collapse.md).
TopologyChange open_collapse_patch(HexMesh& mesh, const OpenCollapsePatch& patch);

/// Throws OperationError when open_collapse(mesh, q1, q2) would refuse; otherwise does nothing.
void check_open_collapse(const HexMesh& mesh, QuadHandle q1, QuadHandle q2);

/// The two-quad OC: q1 and q2 share k = 1, 2 or 3 consecutive edges, have no hex in common and are not both
/// on the boundary; q2 is merged into q1. Deltas (V, E, Q, H): k = 1 (-2, -2, 0, 0), k = 2 (0, 0, 0, 0),
/// k = 3 (+2, +2, 0, 0). OC3 undoes OC1; OC2 undoes OC2.
TopologyChange open_collapse(HexMesh& mesh, QuadHandle q1, QuadHandle q2);

}  // namespace hexdual
