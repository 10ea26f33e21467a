// update_dual: keeping a HexDual up to date after a topology edit, in time proportional to the edit, and
// where the edit really splits a sheet or chord, to the smaller pieces (never to the mesh).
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
// hex_dual.h). The update builds a graph, with a union-find over it: the region with all its links, the
// entities one link away, plus a node per class met, joined to the entities it labels when it is
// untouched (an untouched class lost nothing, so it is still connected). An explored entity outside the
// region whose links have not all been read is open. Why that suffices: a surviving entity of a touched
// class that was not explored reaches, along links the edit did not change (so within its old class), an
// open entity of that class; so a touched class whose open entities all lie in one component has not
// split, and its unexplored rest joins that component (its class node joins it, which can settle others;
// repeated until nothing changes). A class with open entities in several components may have split: a
// search then reads the links of those components' open entities in turn, one component at a time, one
// entity each, joining components whose searches meet, until at most one of them has open entities left;
// the others ran dry, so they are complete classes. This costs about the number of pieces times the size of
// all but the largest, never the whole class unless it really split into large pieces. Then each
// component is one class of the new mesh. One that holds class nodes keeps the smallest of their ids and
// its key (the other classes' keys are pointed at it, O(1), so their unexplored entities follow); one that
// holds none (all its entities were explored) takes a fresh key and an id of a vanished class it met, or
// a new id. Explored entities take their component's key.
// Cost: the update's work is by node of that graph, over flat arrays (a node per explored entity, found
// through the entity's label while the update runs; each touched class keeps a list of its open nodes),
// so it costs what it explores, never a pass over the mesh. AP, FS and their inverses settle in the
// region's neighbourhood (no search). An open-collapse deletes and re-creates the hexes around what it
// merges, and cuts the chords through its quads; the search then finds the reconnections within a few
// entities whenever what it cuts stays connected nearby (beside an earlier OC of the same sheets), and the
// cost is the same on a 10^3- and a 10^6-hex grid (bench/ops_bench BM_OpenCollapseAndInverse,
// BM_OpenCollapsePatchAndInverse). What is bounded is therefore: every AP, FS and inverse, and every OC
// whose cut sheets and chords stay connected near it. What is not: an edit that really splits a sheet or
// chord into two large pieces must give one of them new labels, and no structure that answers sheet_of
// in O(1) and keeps per-sheet lists can avoid reading that piece; the search reads about twice the
// smaller piece (the pieces grow in turn until one runs dry). So the first OC at a fresh place of a grid
// costs O(n) (it splits the chords through its quads), and the OC3 undoing the only OC1 costs O(n^2) (it
// splits a sheet into two layers of (n+1)^2 edges): BM_OpenCollapseSplittingAndInverse, and per entity
// read about twice BM_SheetBreadthFirstSearch, a plain search through the same topology calls (see
// docs/design.md for the numbers). A ring-shaped sheet or chord cut once is read whole before the two
// fronts meet. DualUpdateReport says how many entities the searches read.
// Facts: a sheet's lists, Euler characteristic, boundary loops, orientability and self-intersection need
// a pass over the whole sheet, so they are not kept up to date entity by entity: refresh recomputes them
// for the stale sheets only (those touched, and those crossing a quad whose hexes changed), from a live
// entity recorded by the update. A full rebuild, HexDual::build, stays available.
// All-or-nothing: the update records every label it overwrites and every array it grows, and puts them
// back if it throws (it allocates as it explores, so it can run out of memory anywhere); refresh computes
// everything it needs before it changes anything. Either leaves the dual as it was when it throws.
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

/// What an update cost beyond the region's neighbourhood: entities whose links the search for a possible
/// split read (0 when every touched class settled locally; every edge and quad after a rebuild).
struct DualUpdateReport {
  std::size_t edges_walked = 0;
  std::size_t quads_walked = 0;
};

/// Brings `dual` (the dual of the topology before the edit) up to date with `after`; see above. The hints
/// are not optional: an operation's TopologyChange alone does not name the surviving quads that lost a hex
/// (an inverse pillow's or face shrink's), and without them the sheets come out wrong. After an operation,
/// run it with an EditLog attached and call the overload below, which derives both.
DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                             const DualUpdateHints& hints);

/// The change and the hints an edit log implies: entities created and deleted (net, over the whole log),
/// and the surviving quads and edges whose incidences one dimension up it changed. Throws
/// std::invalid_argument for a log that replaces the whole mesh (EditLog::replaces_mesh).
[[nodiscard]] std::pair<TopologyChange, DualUpdateHints> change_from_edit_log(const EditLog& log);

/// Brings `dual` up to date after the edits in `log` (e.g. an operation run with a log attached, or a
/// journal step): the same as update_dual with change_from_edit_log(log), or a rebuild when the log
/// replaces the whole mesh (refine_uniformly).
DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const EditLog& log);

}  // namespace hexdual
