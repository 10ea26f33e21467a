// update_dual: keeping a HexDual up to date after a topology edit, in time proportional to the sheets and
// chords the edit touched, instead of rebuilding the dual of the whole mesh.
//
// An operation reports what it created and deleted in a TopologyChange, and the surviving entities it
// changed that the change does not name in DualUpdateHints; update_dual(dual, after, change, hints) then makes `dual` equal to HexDual::build(after): the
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
#include "hexdual/mesh/edit_log.h"
#include "hexdual/topology/hex_topology.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// What update_dual cannot read from `after` or from a TopologyChange (topology/topology_change.h):
/// surviving entities whose incidences one dimension up changed. Quads of created and modified hexes are
/// found from the change itself, and quads that lost a hex because it was deleted must be listed here
/// (a deleted hex's quads can no longer be read); so must the edges of a deleted quad that was on no hex.
/// Listing more is harmless (only slower).
struct DualUpdateHints {
  std::vector<EdgeHandle> modified_edges;  ///< alive before and after, with a changed set of quads
  std::vector<QuadHandle> modified_quads;  ///< alive before and after, with a changed set of hexes
};

/// Brings `dual` (the dual of the topology before the edit) up to date with `after`; see above.
void update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                 const DualUpdateHints& hints = {});

/// The change and the hints an edit log implies: entities created and deleted (net, over the whole log),
/// and the surviving quads and edges whose incidences one dimension up it changed.
[[nodiscard]] std::pair<TopologyChange, DualUpdateHints> change_from_edit_log(const EditLog& log);

/// Brings `dual` up to date after the edits in `log` (e.g. an operation run with a log attached, or a
/// journal step): the same as update_dual with change_from_edit_log(log).
void update_dual(HexDual& dual, const HexTopology& after, const EditLog& log);

}  // namespace hexdual
