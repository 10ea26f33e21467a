// update_dual: keeping a HexDual up to date after a topology edit, in time proportional to the edit (not to
// the sheets and chords it touched, nor to the mesh).
//
// An operation reports what it created and deleted in a TopologyChange, and the surviving entities it
// changed that the change does not name in DualUpdateHints (or an EditLog, which implies both).
// update_dual(dual, after, change, hints) then brings every sheet_of and chord_of up to date, and the set of
// sheets and chords: untouched ones keep their ids, new ones take the ids of vanished ones (or new ids).
// The sheets and chords it touched are marked stale; HexDual::refresh(after) recomputes them and
// renumbers everything canonically, after which the dual equals HexDual::build(after), ids and all. The
// refresh costs the size of the stale sheets plus O(sheets + chords): call it when you need to read
// sheets, not after every operation (bench/ops_bench BM_FaceShrinkInverseAndRefresh).
//
// Method (the same for sheets, edges linked through quads, and for chords, quads linked through hexes).
// The region is the entities whose links may have changed: for sheets the created edges, the surviving
// edges whose set of quads changed and the edges of created quads; for chords the created quads and the
// surviving quads whose set of hexes changed. A class (sheet or chord) is touched if it held a deleted or a
// region entity. Every entity keeps a key, and every key an id (see dual_detail::ClassLabels in
// hex_dual.h). The local check builds a small graph: the region and the entities one link away, joined by
// every link at a region entity, plus a node per class met, joined to the entities it labels when it is
// untouched (an untouched class lost nothing, so it is still connected). A touched class cannot have
// split if all its entities in the graph are in one component: any surviving entity of it reaches one of
// its region entities along unchanged links, and those are connected in the new mesh; it then joins that
// component, and the check repeats until nothing changes. When every touched class passes, each component
// is one class of the new mesh: it keeps the smallest id of the classes it joined (the others are merged
// into it in O(1), by pointing their keys at its key) or, holding only created entities, becomes a new
// class; created entities take its key. The cost is that of reading the region's links: constant per
// operation for AP, FS and their inverses, whatever the mesh size (bench/ops_bench). When a touched class
// fails the check (it may have split, as an open-collapse can split a sheet), the classes through the
// region are walked whole and relabelled under new keys: O(their size). Open-collapses, which delete and
// recreate the quads around what they merge, take that path today (tests/dual/dual_update_ops_test.cpp).
// DualUpdateReport says how many entities were walked that way.
//
// Facts: a sheet's lists, Euler characteristic, boundary loops, orientability and self-intersection need
// a pass over the whole sheet, so they are not kept up to date entity by entity: refresh recomputes them
// for the stale sheets only (those touched, and those crossing a quad whose hexes changed), from a live
// entity recorded by the update. A full rebuild, HexDual::build, stays available.
#pragma once

#include <vector>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/topology/hex_topology.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// What update_dual cannot read from `after` or from a TopologyChange (topology/topology_change.h):
/// surviving entities whose incidences one dimension up changed. Quads of created and modified hexes and
/// edges of created quads are found from the change itself; the quads that lost a hex because it was
/// deleted and the surviving edges of deleted quads must be listed here (deleted entities can no longer be
/// read). Listing more is harmless (only slower).
struct DualUpdateHints {
  std::vector<EdgeHandle> modified_edges;  ///< alive before and after, with a changed set of quads
  std::vector<QuadHandle> modified_quads;  ///< alive before and after, with a changed set of hexes
};

/// What an update cost beyond the local check: entities walked because a split could not be ruled out.
struct DualUpdateReport {
  std::size_t edges_walked = 0;
  std::size_t quads_walked = 0;
};

/// Brings `dual` (the dual of the topology before the edit) up to date with `after`; see above.
DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                             const DualUpdateHints& hints = {});

/// The change and the hints an edit log implies: entities created and deleted (net, over the whole log),
/// and the surviving quads and edges whose incidences one dimension up it changed.
[[nodiscard]] std::pair<TopologyChange, DualUpdateHints> change_from_edit_log(const EditLog& log);

/// Brings `dual` up to date after the edits in `log` (e.g. an operation run with a log attached, or a
/// journal step): the same as update_dual with change_from_edit_log(log).
DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const EditLog& log);

}  // namespace hexdual
