// refine_uniformly: every hex into parts^3 hexes, the uniform refinement of a convergence study. Through
// the dual it is every sheet diced into `parts` sheets (ops/dice_sheet.h), and its result is exactly what
// dicing each sheet of the mesh in turn gives (a test checks it in states that are not cell complexes, with a
// sheet crossing itself and a one-sided one), but it is built directly, in time and memory linear in the
// result: each edge of the original is cut into `parts` edges, each quad into parts^2 quads and each hex into
// parts^3 hexes, every new entity owned by the original entity it lies inside (so the two hexes of an
// atomic pillow, which share 5 quads, share the pieces of those quads, and nothing is found by vertex set).
// New vertices: evenly along each edge, then in each quad and each hex the transfinite (Coons) interpolation
// of the points around it: bilinear and trilinear (the even grid of each) where the edges are straight.
// With curved_boundary the boundary edges are curves through the boundary instead (ops' BoundaryCurves:
// PN-triangle cubics on smooth parts, Catmull-Rom cubics along creases, a crease being a boundary edge
// whose two quads' normals differ by more than feature_angle_degrees), so that refining a mesh of a curved
// part gets closer to the part, and the quads and hexes at the boundary follow by the same interpolation.
// Where that inverts a piece that the straight placement leaves valid (a boundary layer thinner than a
// curve's bulge), the piece's new vertices go back half way towards their straight places, up to 6 times,
// then all the way.
// Labels: the
// pieces keep their quad's and hex's labels; a new vertex on the boundary takes the node-set label all the
// corners of its edge or quad share, a new vertex inside none (as dice_sheet).
// The original vertices keep their handles; the edges, quads and hexes are deleted (their slots stay until
// compact()) and the pieces numbered after them. The result lists the change: the entities made, the
// originals deleted, and replaced_hexes (replaced_quads) pairs each original hex (quad) with its first piece,
// so that its element number carries over.
// The edit is recorded as one replacement of the whole mesh (HexMesh::replace_with): the log keeps the
// original, so undo costs nothing more than the original's size, and change_from_edit_log cannot read a
// change from such a log (update_dual rebuilds the dual from it). Inside a larger run (a script's), the quad
// labels that the run's edits before it would carry at the run's end (carry_quad_labels) are carried first,
// so that the pieces get them; the labels that could not be carried are the result's lost_quad_labels.
// Preconditions: 2 <= parts <= 10; every hex with distinct corners and its 12 edges one kernel edge in both
// faces at each (distinct-corners, hex-faces-share-edges, as dice_sheet); the result's handles within the
// kernel's 2^31 (result-fits). All-or-nothing: the result is built in a copy, which replaces the mesh at the
// end, so a failure (or a progress callback that throws) leaves the mesh untouched.
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/mesh/progress_callback.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// The most pieces refine_uniformly cuts an edge into.
inline constexpr int max_refine_parts = 10;

struct RefineOptions {
  /// Put the new boundary vertices on curves through the boundary rather than on the straight edges.
  bool curved_boundary = false;
  /// With curved_boundary: boundary edges whose quads' normals differ by more are creases (followed as
  /// curves of their own, not smoothed over), and so are turns of a crease sharper than it. In (0, 180)
  /// when curved_boundary is set, else refused (feature-angle-in-range).
  double feature_angle_degrees = 30.0;
};

/// Throws the OperationError refine_uniformly would throw for these arguments, if any; changes nothing.
void check_refine_uniformly(const HexMesh& mesh, int parts, const RefineOptions& options = {});

/// Refines every hex into parts^3 hexes; `progress` (if set) hears the fraction of the result built.
TopologyChange refine_uniformly(HexMesh& mesh, int parts, const ProgressCallback& progress = {},
                                const RefineOptions& options = {});

}  // namespace hexdual
