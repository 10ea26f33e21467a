// TopologyChange: what an edit created and deleted, entity by entity.
//
// Every operation returns one, so that callers (the dual's local update, a journal, a smoother working on
// what changed) know exactly which entities are new and which handles are gone. `modified_hexes` lists
// surviving hexes whose quads were replaced.
#pragma once

#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual {

struct TopologyChange {
  std::vector<VertexHandle> created_vertices, deleted_vertices;
  std::vector<EdgeHandle> created_edges, deleted_edges;
  std::vector<QuadHandle> created_quads, deleted_quads;
  std::vector<HexHandle> created_hexes, deleted_hexes;
  std::vector<HexHandle> modified_hexes;
  /// The labels (boundary conditions) the edit could not carry to a successor quad (carry_quad_labels), one
  /// per quad that lost one: callers warn about them.
  std::vector<int> lost_quad_labels;
};

}  // namespace hexdual
