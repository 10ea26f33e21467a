// Incidence checks: downward handles alive, entity-internal consistency, and upward lists that agree with
// the downward ones (one counter per downward slot, no sorting).
#include <algorithm>
#include <array>
#include <cstdint>

#include "validate_checks.h"

namespace hexdual::validation {

namespace {

template <class H>
bool alive(const HexTopology& t, H h) {
  return h.is_valid() && t.is_alive(h);
}

void dead_handle(FindingSink& sink, const std::string& owner, const std::string& target, auto attach) {
  sink.report("dead-handle", Severity::error, [&](Finding& f) {
    f.message = owner + " refers to " + target + ", which does not exist";
    attach(f);
  });
}

bool check_edge(const HexTopology& t, EdgeHandle e, FindingSink& sink) {
  const auto ends = t.edge_vertices(e);
  bool ok = true;
  for (VertexHandle v : ends)
    if (!alive(t, v)) {
      dead_handle(sink, name(e), name(v), [&](Finding& f) { f.edges = {e}; });
      ok = false;
    }
  if (ok && ends[0] == ends[1])
    sink.report("edge-repeated-vertex", Severity::error, [&](Finding& f) {
      f.message = name(e) + " has both ends at " + name(ends[0]);
      f.edges = {e};
      f.vertices = {ends[0]};
    });
  return ok;
}

bool quad_handles_alive(const HexTopology& t, QuadHandle q, FindingSink& sink) {
  bool ok = true;
  for (EdgeHandle e : t.quad_edges(q))
    if (!alive(t, e)) {
      dead_handle(sink, name(q), name(e), [&](Finding& f) { f.quads = {q}; });
      ok = false;
    }
  if (!ok) return false;  // the vertices are read through the edges
  for (VertexHandle v : t.quad_vertices(q))
    if (!alive(t, v)) {
      dead_handle(sink, name(q), name(v), [&](Finding& f) { f.quads = {q}; });
      ok = false;
    }
  for (HexHandle h : t.quad_hexes(q))
    if (h.is_valid() && !t.is_alive(h)) {
      dead_handle(sink, name(q), name(h), [&](Finding& f) { f.quads = {q}; });
      ok = false;
    }
  return ok;
}

void check_quad_sides(const HexTopology& t, QuadHandle q, FindingSink& sink) {
  const auto v = t.quad_vertices(q);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j)
      if (v[i] == v[j])
        sink.report("quad-repeated-vertex", Severity::error, [&](Finding& f) {
          f.message = name(q) + " has " + name(v[i]) + " twice";
          f.quads = {q};
          f.vertices = {v[i]};
        });
  for (int i = 0; i < 4; ++i) {
    const EdgeHandle e = t.quad_edges(q)[i];
    const auto ends = t.edge_vertices(e);
    const VertexHandle a = v[i];
    const VertexHandle b = v[(i + 1) % 4];
    if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) continue;
    sink.report("quad-edge-mismatch", Severity::error, [&](Finding& f) {
      f.message = name(q) + " side " + std::to_string(i) + " is " + name(e) + ", which does not join " +
                  name(a) + " and " + name(b);
      f.quads = {q};
      f.edges = {e};
      f.vertices = {a, b};
    });
  }
}

void check_quad_hexes(const HexTopology& t, QuadHandle q, FindingSink& sink) {
  const auto hexes = t.quad_hexes(q);
  if (hexes[0].is_valid() && hexes[0] == hexes[1])
    sink.report("quad-hex-mismatch", Severity::error, [&](Finding& f) {
      f.message = name(q) + " lists " + name(hexes[0]) + " twice";
      f.quads = {q};
      f.hexes = {hexes[0]};
    });
  for (HexHandle h : hexes)
    if (h.is_valid() && t.local_face(h, q) < 0)
      sink.report("quad-hex-mismatch", Severity::error, [&](Finding& f) {
        f.message = name(q) + " lists " + name(h) + ", which does not have it as a face";
        f.quads = {q};
        f.hexes = {h};
      });
}

bool hex_handles_alive(const HexTopology& t, HexHandle h, FindingSink& sink) {
  bool ok = true;
  for (VertexHandle v : t.hex_vertices(h))
    if (!alive(t, v)) {
      dead_handle(sink, name(h), name(v), [&](Finding& f) { f.hexes = {h}; });
      ok = false;
    }
  for (QuadHandle q : t.hex_quads(h))
    if (!alive(t, q)) {
      dead_handle(sink, name(h), name(q), [&](Finding& f) { f.hexes = {h}; });
      ok = false;
    }
  return ok;
}

void check_hex_faces(const HexTopology& t, HexHandle h, FindingSink& sink) {
  std::array<VertexHandle, 8> sorted;
  std::ranges::copy(t.hex_vertices(h), sorted.begin());
  std::ranges::sort(sorted);
  if (const auto repeated = std::adjacent_find(sorted.begin(), sorted.end()); repeated != sorted.end())
    sink.report("hex-repeated-vertex", Severity::error, [&](Finding& f) {
      f.message = name(h) + " has " + name(*repeated) + " at more than one corner";
      f.hexes = {h};
      f.vertices = {*repeated};
    });
  for (int face = 0; face < 6; ++face) {
    const QuadHandle q = t.hex_quads(h)[face];
    if (!same_cycle(t.quad_vertices(q), hex_face_vertices(t, h, face)))
      sink.report("hex-face-mismatch", Severity::error, [&](Finding& f) {
        f.message = name(h) + " face " + std::to_string(face) + " is " + name(q) +
                    ", whose vertex cycle is not that face's corners";
        f.hexes = {h};
        f.quads = {q};
      });
    const auto on = t.quad_hexes(q);
    if (on[0] != h && on[1] != h)
      sink.report("quad-hex-mismatch", Severity::error, [&](Finding& f) {
        f.message = name(h) + " has face " + name(q) + ", which does not list it";
        f.hexes = {h};
        f.quads = {q};
      });
  }
}

// Upward lists against downward incidences without sorting: every listed (lower, upper) pair must be a
// downward incidence, listed at most once (a counter per downward slot), and every downward slot must be
// listed, which with the first two makes the upward multiset equal to the downward one.

void upward_mismatch(FindingSink& sink, const std::string& message, auto attach) {
  sink.report("upward-incidence-mismatch", Severity::error, [&](Finding& f) {
    f.message = message;
    attach(f);
  });
}

/// The end of e at v not yet counted (0 or 1), or -1 when v is not an end of e or both are counted.
int uncounted_end(const HexTopology& t, EdgeHandle e, VertexHandle v, const std::vector<std::uint8_t>& listed) {
  const auto ends = t.edge_vertices(e);
  for (int end = 0; end < 2; ++end)
    if (ends[end] == v && !listed[2 * std::size_t{e.index()} + end]) return end;
  return -1;
}

void check_vertex_edge_lists(const HexTopology& t, FindingSink& sink) {
  std::vector<std::uint8_t> listed(2 * std::size_t{t.edge_capacity()}, 0);  // per edge end
  for (VertexHandle v : t.vertices())
    for (EdgeHandle e : t.edges_at_vertex(v)) {
      const int end = alive(t, e) ? uncounted_end(t, e, v, listed) : -1;
      if (end >= 0) {
        listed[2 * std::size_t{e.index()} + end] = 1;
        continue;
      }
      upward_mismatch(sink, name(v) + " lists " + name(e) + ", which does not exist, does not end there, or is listed twice",
                      [&](Finding& f) {
                        f.vertices = {v};
                        f.edges = {e};
                      });
    }
  for (EdgeHandle e : t.edges())
    for (int end = 0; end < 2; ++end)
      if (!listed[2 * std::size_t{e.index()} + end]) {
        const VertexHandle v = t.edge_vertices(e)[end];
        upward_mismatch(sink, name(e) + " ends at " + name(v) + ", but " + name(v) + " does not list it",
                        [&](Finding& f) {
                          f.vertices = {v};
                          f.edges = {e};
                        });
      }
}

/// The side of q on e not yet counted, or -1.
int uncounted_side(const HexTopology& t, QuadHandle q, EdgeHandle e, const std::vector<std::uint8_t>& listed) {
  for (int side = 0; side < 4; ++side)
    if (t.quad_edges(q)[side] == e && !listed[4 * std::size_t{q.index()} + side]) return side;
  return -1;
}

void check_edge_quad_lists(const HexTopology& t, FindingSink& sink) {
  std::vector<std::uint8_t> listed(4 * std::size_t{t.quad_capacity()}, 0);  // per quad side
  for (EdgeHandle e : t.edges())
    for (QuadHandle q : t.quads_at_edge(e)) {
      const int side = alive(t, q) ? uncounted_side(t, q, e, listed) : -1;
      if (side >= 0) {
        listed[4 * std::size_t{q.index()} + side] = 1;
        continue;
      }
      upward_mismatch(sink, name(e) + " lists " + name(q) + ", which does not exist, does not have it as a side, or is listed twice",
                      [&](Finding& f) {
                        f.edges = {e};
                        f.quads = {q};
                      });
    }
  for (QuadHandle q : t.quads())
    for (int side = 0; side < 4; ++side)
      if (!listed[4 * std::size_t{q.index()} + side]) {
        const EdgeHandle e = t.quad_edges(q)[side];
        upward_mismatch(sink, name(q) + " has side " + name(e) + ", but " + name(e) + " does not list it",
                        [&](Finding& f) {
                          f.edges = {e};
                          f.quads = {q};
                        });
      }
}

}  // namespace

bool check_incidences(const HexTopology& topology, FindingSink& sink) {
  bool all_alive = true;
  for (EdgeHandle e : topology.edges()) all_alive = check_edge(topology, e, sink) && all_alive;
  for (QuadHandle q : topology.quads()) {
    if (!quad_handles_alive(topology, q, sink)) {
      all_alive = false;
      continue;
    }
    check_quad_sides(topology, q, sink);
    check_quad_hexes(topology, q, sink);
  }
  for (HexHandle h : topology.hexes()) {
    if (!hex_handles_alive(topology, h, sink)) {
      all_alive = false;
      continue;
    }
    check_hex_faces(topology, h, sink);
  }
  if (!all_alive) return false;
  check_vertex_edge_lists(topology, sink);
  check_edge_quad_lists(topology, sink);
  return true;
}

}  // namespace hexdual::validation
