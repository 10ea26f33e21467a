// The boundary (quads on exactly one hex) must be a closed 2-manifold: each boundary edge on exactly two
// boundary quads, and the boundary quads at each boundary vertex joined through their edges at that vertex
// into a single umbrella.
#include <algorithm>
#include <span>
#include <vector>

#include "union_find.h"
#include "validate_checks.h"

namespace hexdual::validation {

namespace {

void check_boundary_edges(const HexTopology& t, FindingSink& sink) {
  std::vector<std::uint32_t> boundary_quads_at(t.edge_capacity(), 0);
  for (QuadHandle q : t.quads())
    if (t.is_boundary(q))
      for (EdgeHandle e : t.quad_edges(q)) ++boundary_quads_at[e.index()];
  for (EdgeHandle e : t.edges()) {
    const std::uint32_t count = boundary_quads_at[e.index()];
    if (count == 0 || count == 2) continue;
    sink.report("boundary-edge-not-on-two-quads", Severity::error, [&](Finding& f) {
      f.edges = {e};
      for (QuadHandle q : t.quads_at_edge(e))
        if (t.is_boundary(q)) f.quads.push_back(q);
      f.message = name(e) + " is on " + std::to_string(count) + " boundary quads; a closed boundary has 2";
    });
  }
}

/// A boundary quad's corner: the vertex and the quad's two sides that meet there.
struct Corner {
  VertexHandle vertex;
  EdgeHandle incoming;
  EdgeHandle outgoing;
  QuadHandle quad;
  auto operator<=>(const Corner&) const = default;
};

std::vector<Corner> boundary_corners(const HexTopology& t) {
  std::vector<Corner> corners;
  for (QuadHandle q : t.quads()) {
    if (!t.is_boundary(q)) continue;
    for (int i = 0; i < 4; ++i)
      corners.push_back({t.quad_vertices(q)[i], t.quad_edges(q)[(i + 3) % 4], t.quad_edges(q)[i], q});
  }
  std::ranges::sort(corners);
  return corners;
}

/// Number of umbrellas at one vertex: its boundary quads joined through the edges they share there.
std::size_t count_umbrellas(std::span<const Corner> at_vertex, std::vector<EdgeHandle>& edges, UnionFind& sets) {
  edges.clear();
  for (const Corner& c : at_vertex) {
    edges.push_back(c.incoming);
    edges.push_back(c.outgoing);
  }
  std::ranges::sort(edges);
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto local = [&](EdgeHandle e) { return static_cast<std::uint32_t>(std::ranges::lower_bound(edges, e) - edges.begin()); };
  sets.reset(edges.size());
  for (const Corner& c : at_vertex) sets.unite(local(c.incoming), local(c.outgoing));
  return sets.num_sets();
}

void check_boundary_vertices(const HexTopology& t, FindingSink& sink) {
  const std::vector<Corner> corners = boundary_corners(t);
  std::vector<EdgeHandle> edges;
  UnionFind sets;
  for (std::size_t begin = 0; begin < corners.size();) {
    std::size_t end = begin + 1;
    while (end < corners.size() && corners[end].vertex == corners[begin].vertex) ++end;
    const std::span<const Corner> at_vertex(corners.data() + begin, end - begin);
    const std::size_t umbrellas = count_umbrellas(at_vertex, edges, sets);
    if (umbrellas != 1)
      sink.report("boundary-vertex-not-one-umbrella", Severity::error, [&](Finding& f) {
        const VertexHandle v = at_vertex.front().vertex;
        f.vertices = {v};
        for (const Corner& c : at_vertex) f.quads.push_back(c.quad);
        f.message = "the boundary quads at " + name(v) + " form " + std::to_string(umbrellas) +
                    " umbrellas; a closed 2-manifold has 1";
      });
    begin = end;
  }
}

}  // namespace

void check_boundary_manifold(const HexTopology& topology, FindingSink& sink) {
  check_boundary_edges(topology, sink);
  check_boundary_vertices(topology, sink);
}

}  // namespace hexdual::validation
