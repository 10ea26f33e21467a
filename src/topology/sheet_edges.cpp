#include "hexdual/topology/sheet_edges.h"

#include <unordered_set>

namespace hexdual {

std::vector<EdgeHandle> sheet_edges(const HexTopology& topology, EdgeHandle e) {
  std::vector<EdgeHandle> edges{e};
  std::unordered_set<std::uint32_t> seen{e.index()};
  for (std::size_t next = 0; next < edges.size(); ++next)
    for (QuadHandle q : topology.quads_at_edge(edges[next]))
      if (const EdgeHandle across = topology.opposite_edge(q, edges[next]); seen.insert(across.index()).second)
        edges.push_back(across);
  return edges;
}

}  // namespace hexdual
