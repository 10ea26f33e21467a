// update_dual: keeping a HexDual up to date after a topology edit, in time proportional to the sheets and
// chords the edit touched, instead of rebuilding the dual of the whole mesh.
//
// An operation reports what it created and deleted, and which surviving entities it changed, in a
// TopologyChange; update_dual(dual, after, change) then makes `dual` equal to HexDual::build(after): the
// same ids, the same contents (operator==), not merely the same up to renumbering.
//
// Method. A sheet's edges, and all it records, can only change if an edge or a quad on it changed, so the
// touched sheets are: the sheets (in the dual before the edit) of deleted and modified edges, of the edges of
// deleted and modified quads (through those quads' chords, since a deleted quad's edges can no longer be read),
// of the edges of created and modified quads that existed before; plus created edges. The touched chords are
// the chords of deleted and modified quads, and the new ones through created and modified quads. Touched
// sheets and chords are dropped; the new ones through their surviving edges and quads are re-extracted
// from `after` by walks over those sheets and chords alone (the same rules as HexDual::build, so their
// contents are canonical). Untouched sheets and chords keep their contents. Last, ids are made those of a
// full rebuild: sheets ordered by smallest edge, chords by smallest quad, by merging the kept (already in
// order) with the re-extracted (sorted); chords' sheet ids are refreshed. That renumbering is the one step
// that is not local: O(number of sheets + number of chords) moves and integer writes, never anything per
// edge or quad of the mesh, because a HexDual finds an edge's sheet through the sheet's smallest edge,
// which renumbering does not change. Dense ids equal to a rebuild cannot avoid it: a new sheet whose
// smallest edge is small shifts every later id. Growing the per-handle arrays to the new capacities is
// amortised O(1) per created entity. A full rebuild, HexDual::build, stays available.
#pragma once

#include <vector>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/topology/hex_topology.h"

namespace hexdual {

/// What an edit did to the topology. Handles are those of the topology after the edit (no compaction in
/// between); deleted handles are the tombstones the edit left. "Modified" means alive before and after,
/// with a changed set of incident entities one dimension up: an edge whose quads changed, a quad whose
/// hexes changed (it gained or lost a hex). An operation must list every such edge and quad that is not
/// itself created or deleted; listing more is harmless (only slower).
struct TopologyChange {
  std::vector<VertexHandle> created_vertices, deleted_vertices;
  std::vector<EdgeHandle> created_edges, deleted_edges, modified_edges;
  std::vector<QuadHandle> created_quads, deleted_quads, modified_quads;
  std::vector<HexHandle> created_hexes, deleted_hexes;
};

/// Brings `dual` (the dual of the topology before the edit) up to date with `after`; see above.
void update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change);

}  // namespace hexdual
