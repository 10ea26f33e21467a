// Conformity: every vertex bounds an edge, every edge a quad, every quad a hex (paper, section 4.1: a
// dangling quad or edge means the mesh is not conformal).
#include <vector>

#include "validate_checks.h"

namespace hexdual::validation {

namespace {

void check_vertices(const HexTopology& t, FindingSink& sink) {
  std::vector<std::uint8_t> on_edge(t.vertex_capacity(), 0);
  for (EdgeHandle e : t.edges())
    for (VertexHandle v : t.edge_vertices(e)) on_edge[v.index()] = 1;
  for (VertexHandle v : t.vertices())
    if (!on_edge[v.index()])
      sink.report("dangling-vertex", Severity::error, [&](Finding& f) {
        f.message = name(v) + " is on no edge";
        f.vertices = {v};
      });
}

void check_edges(const HexTopology& t, FindingSink& sink) {
  std::vector<std::uint8_t> on_quad(t.edge_capacity(), 0);
  for (QuadHandle q : t.quads())
    for (EdgeHandle e : t.quad_edges(q)) on_quad[e.index()] = 1;
  for (EdgeHandle e : t.edges())
    if (!on_quad[e.index()])
      sink.report("dangling-edge", Severity::error, [&](Finding& f) {
        const auto ends = t.edge_vertices(e);
        f.message = name(e) + " (" + name(ends[0]) + " - " + name(ends[1]) + ") is on no quad";
        f.edges = {e};
        f.vertices = {ends[0], ends[1]};
      });
}

void check_quads(const HexTopology& t, FindingSink& sink) {
  for (QuadHandle q : t.quads())
    if (t.num_quad_hexes(q) == 0)
      sink.report("dangling-quad", Severity::error, [&](Finding& f) {
        f.message = name(q) + " is on no hex";
        f.quads = {q};
        const auto v = t.quad_vertices(q);
        f.vertices.assign(v.begin(), v.end());
      });
}

}  // namespace

void check_dangling(const HexTopology& topology, FindingSink& sink) {
  check_vertices(topology, sink);
  check_edges(topology, sink);
  check_quads(topology, sink);
}

}  // namespace hexdual::validation
