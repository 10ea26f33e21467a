// The cells of a sheet diagram, read from the topology and the dual (the layout is in sheet_diagram_layout.cpp).
#include "hexdual/dual/sheet_diagram.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

std::array<int, 4> reference_edges_in_direction(int direction) {
  static constexpr std::array<std::array<int, 4>, 3> by_direction{{{0, 2, 6, 4}, {1, 3, 7, 5}, {8, 9, 10, 11}}};
  return by_direction.at(static_cast<std::size_t>(direction));
}

namespace {

int reference_edge_direction(int reference_edge) { return reference_edge >= 8 ? 2 : reference_edge % 2; }

bool joins(const HexTopology& topology, EdgeHandle e, VertexHandle a, VertexHandle b) {
  const auto ends = topology.edge_vertices(e);
  return (ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a);
}

// The edge of quad q joining a and b, or an invalid handle.
EdgeHandle quad_edge_joining(const HexTopology& topology, QuadHandle q, VertexHandle a, VertexHandle b) {
  for (EdgeHandle e : topology.quad_edges(q)) {
    if (joins(topology, e, a, b)) return e;
  }
  return {};
}

bool face_has_corner(int face, int corner) {
  const auto& corners = reference_hex::face_corners[static_cast<std::size_t>(face)];
  return std::find(corners.begin(), corners.end(), corner) != corners.end();
}

}  // namespace

std::array<EdgeHandle, 12> hex_edges(const HexTopology& topology, HexHandle h) {
  std::array<EdgeHandle, 12> edges{};
  const auto corners = topology.hex_vertices(h);
  const auto quads = topology.hex_quads(h);
  for (int k = 0; k < reference_hex::num_edges; ++k) {
    const auto [ca, cb] = reference_hex::edge_corners[static_cast<std::size_t>(k)];
    for (int f = 0; f < reference_hex::num_faces && !edges[k].is_valid(); ++f) {
      if (face_has_corner(f, ca) && face_has_corner(f, cb) && quads[f].is_valid()) {
        edges[k] = quad_edge_joining(topology, quads[f], corners[ca], corners[cb]);
      }
    }
  }
  return edges;
}

int direction_in_hex(const HexTopology& topology, HexHandle h, EdgeHandle e) {
  const auto edges = hex_edges(topology, h);
  const auto found = std::find(edges.begin(), edges.end(), e);
  return found == edges.end() ? -1 : reference_edge_direction(static_cast<int>(found - edges.begin()));
}

std::size_t SheetDiagram::num_hex_vertices() const {
  return static_cast<std::size_t>(std::count_if(vertices.begin(), vertices.end(), [](const DiagramVertex& v) {
    return v.kind == DiagramVertexKind::hex;
  }));
}

namespace {

std::string loops_text(std::size_t loops) {
  return std::to_string(loops) + (loops == 1 ? " boundary loop" : " boundary loops");
}

}  // namespace

std::string SheetDiagram::topology_name() const {
  const long long chi = euler_characteristic();
  const std::size_t loops = boundary_loops.size();
  if (orientable) {
    if (loops == 0 && chi == 2) return "sphere";
    if (loops == 0 && chi == 0) return "torus";
    if (loops == 1 && chi == 1) return "disk";
    if (loops == 2 && chi == 0) return "annulus";
  } else {
    if (loops == 0 && chi == 1) return "projective plane";
    if (loops == 0 && chi == 0) return "Klein bottle";
    if (loops == 1 && chi == 0) return "Moebius band";
  }
  return std::string(orientable ? "orientable" : "non-orientable") + " surface with " + loops_text(loops);
}

namespace {

// Builds one diagram; the maps find a diagram vertex or edge from the mesh entity it stands for.
template <class T>
void sort_unique(std::vector<T>& values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

class DiagramBuilder {
 public:
  DiagramBuilder(const HexTopology& topology, const HexDual& dual, SheetId sheet)
      : topology_(topology), dual_(dual), sheet_(sheet) {
    const Sheet& s = dual.sheet(sheet);
    diagram_.sheet = sheet;
    diagram_.orientable = s.orientable;
    diagram_.self_intersecting = s.self_intersecting;
    edges_.assign(s.edges.begin(), s.edges.end());
    std::sort(edges_.begin(), edges_.end());
  }

  SheetDiagram build() {
    std::vector<QuadHandle> quads;
    for (EdgeHandle e : edges_) {
      const auto at_edge = topology_.quads_at_edge(e);
      quads.insert(quads.end(), at_edge.begin(), at_edge.end());
    }
    sort_unique(quads);
    std::vector<HexHandle> hexes;
    for (QuadHandle q : quads) {
      for (HexHandle h : topology_.quad_hexes(q)) {
        if (h.is_valid()) hexes.push_back(h);
      }
    }
    sort_unique(hexes);
    for (HexHandle h : hexes) add_hex_vertices(h);
    for (QuadHandle q : quads) add_quad_crossings(q);
    for (EdgeHandle e : edges_) add_boundary_segment(e);
    for (EdgeHandle e : edges_) add_face(e);
    find_boundary_loops();
    return std::move(diagram_);
  }

 private:
  static std::uint64_t key(std::uint32_t index, int local) { return std::uint64_t{index} * 4 + static_cast<std::uint64_t>(local); }

  void add_hex_vertices(HexHandle h) {
    const auto edges = hex_edges(topology_, h);
    for (int d = 0; d < 3; ++d) {
      const EdgeHandle e = edges[static_cast<std::size_t>(reference_edges_in_direction(d)[0])];
      if (!e.is_valid() || dual_.sheet_of(e) != sheet_) continue;
      hex_vertex_[key(h.index(), d)] = static_cast<int>(diagram_.vertices.size());
      diagram_.vertices.push_back({DiagramVertexKind::hex, h, d, {}, -1});
    }
  }

  int hex_vertex(HexHandle h, EdgeHandle e) const {
    const auto found = hex_vertex_.find(key(h.index(), direction_in_hex(topology_, h, e)));
    return found == hex_vertex_.end() ? -1 : found->second;
  }

  int boundary_vertex(QuadHandle q, int pair) const {
    const auto found = boundary_vertex_.find(key(q.index(), pair));
    return found == boundary_vertex_.end() ? -1 : found->second;
  }

  int add_boundary_vertex(QuadHandle q, int pair) {
    const int id = static_cast<int>(diagram_.vertices.size());
    boundary_vertex_[key(q.index(), pair)] = id;
    diagram_.vertices.push_back({DiagramVertexKind::boundary_quad, {}, -1, q, pair});
    return id;
  }

  void add_quad_crossings(QuadHandle q) {
    const auto quad_edges = topology_.quad_edges(q);
    for (int pair = 0; pair < 2; ++pair) {
      const EdgeHandle e = quad_edges[static_cast<std::size_t>(pair)];
      if (dual_.sheet_of(e) != sheet_) continue;
      const auto hexes = topology_.quad_hexes(q);
      if (!hexes[0].is_valid()) continue;
      const int a = hex_vertex(hexes[0], e);
      const int b = hexes[1].is_valid() ? hex_vertex(hexes[1], e) : add_boundary_vertex(q, pair);
      if (a < 0 || b < 0) continue;
      diagram_edge_[key(q.index(), pair)] = static_cast<int>(diagram_.edges.size());
      diagram_.edges.push_back(
          {a, b, q, pair, dual_.sheet_of(quad_edges[static_cast<std::size_t>(1 - pair)]), dual_.chord_of(q)});
    }
  }

  int pair_of(QuadHandle q, EdgeHandle e) const { return topology_.local_edge(q, e) % 2; }

  void add_boundary_segment(EdgeHandle e) {
    const EdgeStar star = topology_.edge_star(e);
    if (star.closed || star.quads.size() < 2) return;
    const QuadHandle first = star.quads.front();
    const QuadHandle last = star.quads.back();
    const int a = boundary_vertex(first, pair_of(first, e));
    const int b = boundary_vertex(last, pair_of(last, e));
    if (a < 0 || b < 0) return;
    boundary_segment_[e.index()] = static_cast<int>(diagram_.boundary.size());
    diagram_.boundary.push_back({a, b, e});
  }

  // Sides in star order: for a cycle, edges[i] (the crossing of quads[i]) joins hexes[i-1] and hexes[i]; for a
  // fan the cycle runs from the first boundary vertex through the hexes to the last and the segment closes it.
  void add_face(EdgeHandle e) {
    const EdgeStar star = topology_.edge_star(e);
    DiagramFace face;
    face.edge = e;
    auto push_vertex = [&face](int v) {
      if (v >= 0) face.vertices.push_back(v);
    };
    if (star.closed) {
      if (!star.hexes.empty()) push_vertex(hex_vertex(star.hexes.back(), e));
      for (std::size_t i = 0; i + 1 < star.hexes.size(); ++i) push_vertex(hex_vertex(star.hexes[i], e));
    } else if (!star.quads.empty()) {
      push_vertex(boundary_vertex(star.quads.front(), pair_of(star.quads.front(), e)));
      for (HexHandle h : star.hexes) push_vertex(hex_vertex(h, e));
      push_vertex(boundary_vertex(star.quads.back(), pair_of(star.quads.back(), e)));
    }
    for (QuadHandle q : star.quads) {
      const auto found = diagram_edge_.find(key(q.index(), pair_of(q, e)));
      if (found != diagram_edge_.end()) face.edges.push_back(found->second);
    }
    const auto segment = boundary_segment_.find(e.index());
    if (segment != boundary_segment_.end()) face.boundary_segment = segment->second;
    diagram_.faces.push_back(std::move(face));
  }

  // Each boundary vertex has two segments (its quad's two edges of the pair); walk them into cycles.
  void find_boundary_loops() {
    std::unordered_map<int, std::vector<int>> segments_at;
    for (std::size_t s = 0; s < diagram_.boundary.size(); ++s) {
      segments_at[diagram_.boundary[s].a].push_back(static_cast<int>(s));
      segments_at[diagram_.boundary[s].b].push_back(static_cast<int>(s));
    }
    std::vector<bool> used(diagram_.boundary.size(), false);
    for (std::size_t start = 0; start < diagram_.boundary.size(); ++start) {
      if (used[start]) continue;
      std::vector<int> loop;
      int segment = static_cast<int>(start);
      int vertex = diagram_.boundary[start].a;
      while (segment >= 0) {
        used[static_cast<std::size_t>(segment)] = true;
        loop.push_back(vertex);
        const BoundarySegment& s = diagram_.boundary[static_cast<std::size_t>(segment)];
        vertex = s.a == vertex ? s.b : s.a;
        segment = -1;
        for (int next : segments_at[vertex]) {
          if (!used[static_cast<std::size_t>(next)]) {
            segment = next;
            break;
          }
        }
      }
      diagram_.boundary_loops.push_back(std::move(loop));
    }
  }

  const HexTopology& topology_;
  const HexDual& dual_;
  SheetId sheet_;
  std::vector<EdgeHandle> edges_;
  SheetDiagram diagram_;
  std::unordered_map<std::uint64_t, int> hex_vertex_;
  std::unordered_map<std::uint64_t, int> boundary_vertex_;
  std::unordered_map<std::uint64_t, int> diagram_edge_;
  std::unordered_map<std::uint32_t, int> boundary_segment_;
};

}  // namespace

SheetDiagram build_sheet_diagram(const HexTopology& topology, const HexDual& dual, SheetId sheet) {
  require_sheet_of(topology, dual, sheet, "build_sheet_diagram");
  SheetDiagram diagram = DiagramBuilder(topology, dual, sheet).build();
  lay_out_sheet_diagram(diagram);
  return diagram;
}

std::vector<SheetDiagram> build_sheet_diagrams(const HexTopology& topology, const HexDual& dual) {
  std::vector<SheetDiagram> diagrams;
  diagrams.reserve(dual.sheets().size());
  for (const Sheet& sheet : dual.sheets()) diagrams.push_back(build_sheet_diagram(topology, dual, sheet.id));
  return diagrams;
}

}  // namespace hexdual
