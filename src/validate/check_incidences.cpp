// Incidence checks: downward handles alive, entity-internal consistency, and upward lists that agree with
// the downward ones (compared in bulk as sorted lists of pairs).
#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <type_traits>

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

using Pair = std::uint64_t;  // (lower entity index << 32) | upper entity index
Pair pair_of(std::uint32_t lower, std::uint32_t upper) { return (Pair{lower} << 32) | upper; }

template <class Lower, class Upper>
void report_pair_differences(std::vector<Pair>& downward, std::vector<Pair>& upward, FindingSink& sink) {
  std::ranges::sort(downward);
  std::ranges::sort(upward);
  std::vector<Pair> missing_up;
  std::vector<Pair> extra_up;
  std::ranges::set_difference(downward, upward, std::back_inserter(missing_up));
  std::ranges::set_difference(upward, downward, std::back_inserter(extra_up));
  auto report = [&](Pair p, const char* how) {
    const Lower lower(static_cast<std::uint32_t>(p >> 32));
    const Upper upper(static_cast<std::uint32_t>(p & 0xffffffffu));
    sink.report("upward-incidence-mismatch", Severity::error, [&](Finding& f) {
      f.message = name(lower) + " and " + name(upper) + ": " + how;
      if constexpr (std::is_same_v<Lower, VertexHandle>) {
        f.vertices = {lower};
        f.edges = {upper};
      } else {
        f.edges = {lower};
        f.quads = {upper};
      }
    });
  };
  for (Pair p : missing_up) report(p, "the upward list misses an incidence the downward one has");
  for (Pair p : extra_up) report(p, "the upward list has an incidence the downward one lacks");
}

void check_vertex_edge_lists(const HexTopology& t, FindingSink& sink) {
  std::vector<Pair> downward;
  std::vector<Pair> upward;
  downward.reserve(2 * t.num_edges());
  upward.reserve(2 * t.num_edges());
  for (EdgeHandle e : t.edges())
    for (VertexHandle v : t.edge_vertices(e)) downward.push_back(pair_of(v.index(), e.index()));
  for (VertexHandle v : t.vertices())
    for (EdgeHandle e : t.edges_at_vertex(v)) upward.push_back(pair_of(v.index(), e.index()));
  report_pair_differences<VertexHandle, EdgeHandle>(downward, upward, sink);
}

void check_edge_quad_lists(const HexTopology& t, FindingSink& sink) {
  std::vector<Pair> downward;
  std::vector<Pair> upward;
  downward.reserve(4 * t.num_quads());
  upward.reserve(4 * t.num_quads());
  for (QuadHandle q : t.quads())
    for (EdgeHandle e : t.quad_edges(q)) downward.push_back(pair_of(e.index(), q.index()));
  for (EdgeHandle e : t.edges())
    for (QuadHandle q : t.quads_at_edge(e)) upward.push_back(pair_of(e.index(), q.index()));
  report_pair_differences<EdgeHandle, QuadHandle>(downward, upward, sink);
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
