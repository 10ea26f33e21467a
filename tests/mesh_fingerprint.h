// A full fingerprint of a mesh as a string, for tests and the operation-script fuzz target (so it needs no
// GoogleTest): every live entity with its handle and incidences, every position and label. Equal strings
// mean the same state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual::test {

/// Writes " <prefix><id>" for each handle of the range, sorted by id (an invalid handle as the largest).
template <class Range>
void write_sorted_ids(std::ostream& out, const char* prefix, const Range& handles) {
  std::vector<std::uint32_t> ids;
  for (const auto h : handles) ids.push_back(h.is_valid() ? h.index() : ~0U);
  std::sort(ids.begin(), ids.end());
  for (const std::uint32_t id : ids) out << ' ' << prefix << id;
}

/// Downward incidences in order; upward ones (edges at a vertex, quads at an edge, hexes at a quad) as
/// sets, because an undo may give back the quads around an edge starting at another of them.
inline std::string fingerprint(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  std::ostringstream out;
  out.precision(17);
  for (VertexHandle v : t.vertices()) {
    out << 'v' << v.index() << ' ' << mesh.position(v).transpose() << ' ' << mesh.vertex_label(v);
    write_sorted_ids(out, "e", t.edges_at_vertex(v));
    out << '\n';
  }
  for (EdgeHandle e : t.edges()) {
    out << 'e' << e.index() << ' ' << t.edge_vertices(e)[0].index() << ' ' << t.edge_vertices(e)[1].index();
    write_sorted_ids(out, "q", t.quads_at_edge(e));
    out << '\n';
  }
  for (QuadHandle q : t.quads()) {
    out << 'q' << q.index();
    for (EdgeHandle e : t.quad_edges(q)) out << " e" << e.index();
    for (VertexHandle v : t.quad_vertices(q)) out << " v" << v.index();
    write_sorted_ids(out, "h", t.quad_hexes(q));
    out << ' ' << mesh.quad_label(q) << '\n';
  }
  for (HexHandle h : t.hexes()) {
    out << 'h' << h.index();
    for (VertexHandle v : t.hex_vertices(h)) out << " v" << v.index();
    for (QuadHandle q : t.hex_quads(h)) out << " q" << q.index();
    out << ' ' << mesh.hex_label(h) << '\n';
  }
  return out.str();
}

}  // namespace hexdual::test
