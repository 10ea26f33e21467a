// TopologyChange: what an edit created and deleted, entity by entity.
//
// Every operation returns one, so that callers (the dual's local update, a journal, a smoother working on
// what changed) know exactly which entities are new and which handles are gone. `modified_hexes` lists
// surviving hexes whose quads were replaced. `replaced_hexes` pairs a deleted hex with the created hex that
// takes its place (face shrink's H and K become H' and K'; an open-collapse re-creates the hexes it merges
// through; a flip re-creates neighbours of its place), so that an element keeps its number through the edit; `replaced_quads` does the same for quads, for their labels.
#pragma once

#include <utility>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual {

struct TopologyChange {
  std::vector<VertexHandle> created_vertices, deleted_vertices;
  std::vector<EdgeHandle> created_edges, deleted_edges;
  std::vector<QuadHandle> created_quads, deleted_quads;
  std::vector<HexHandle> created_hexes, deleted_hexes;
  std::vector<HexHandle> modified_hexes;
  /// (deleted, created) pairs: the created hex is the deleted one changed, not a new element. Each hex is in
  /// at most one pair. For an operation both are also in the lists above (a flip's net change lists there
  /// only its place's hexes: see apply_flip.h).
  std::vector<std::pair<HexHandle, HexHandle>> replaced_hexes;
  /// (deleted, created) pairs of quads: the created quad is the deleted one rebuilt on other vertices (a
  /// pillow's faces of the set), so that it takes the deleted one's label (carry_quad_labels).
  std::vector<std::pair<QuadHandle, QuadHandle>> replaced_quads;
  /// The labels (boundary conditions) the edit could not carry to a successor quad (carry_quad_labels), one
  /// per quad that lost one: callers warn about them.
  std::vector<int> lost_quad_labels;
};

}  // namespace hexdual
