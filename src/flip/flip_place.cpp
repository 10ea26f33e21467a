#include "hexdual/flip/flip_place.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <set>
#include <unordered_set>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/isomorphism.h"

namespace hexdual {

namespace {

using namespace reference_hex;

// How the side's hexes are reached from hex 0 through shared quads, and what must hold inside it.
struct Pattern {
  struct Step {
    std::size_t hex = 0, parent = 0;
    int parent_face = 0, face = 0;  // the shared quad's local face in the parent and in the hex
  };
  struct SharedQuad {
    std::size_t a = 0, b = 0;
    int face_a = 0, face_b = 0;
  };
  HexMesh side;
  std::vector<Step> order;  // order[0] is hex 0 (parent fields unused)
  std::vector<SharedQuad> shared;
  std::vector<std::pair<std::size_t, int>> boundary;  // (hex, local face) of each boundary quad
  std::vector<std::uint32_t> inner_vertices;
  std::vector<std::array<std::uint32_t, 2>> inner_edges;
  // The other side's hexes, their corners as this side's vertex indices (-1: a vertex inside), and its
  // boundary edges and quads as sorted index lists: what the flip will put where the place is.
  std::vector<std::array<std::int64_t, 8>> other_hexes;
  std::set<std::vector<std::int64_t>> other_boundary_faces;
};

// The corners of the other side in this side's vertex numbering (the two share their boundary vertices,
// at the same positions).
void add_other_side(Pattern& p, std::string_view name) {
  const HexMesh other = make_bern_flip_side(bern_flip_other_side(name));
  const HexTopology& o = other.topology();
  const auto pairs = pair_boundary_vertices(other, p.side, 1e-9);
  if (!pairs) throw std::logic_error("the two sides of flip " + std::string(name) + " do not share a boundary");
  std::map<VertexHandle, std::int64_t> index;
  for (const auto& [b, a] : *pairs) index[b] = a.index();
  auto as_index = [&](VertexHandle v) { return index.contains(v) ? index.at(v) : std::int64_t{-1}; };
  for (HexHandle h : o.hexes()) {
    std::array<std::int64_t, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = as_index(o.hex_vertices(h)[c]);
    p.other_hexes.push_back(corners);
  }
  for (QuadHandle q : o.quads()) {
    if (!o.is_boundary(q)) continue;
    std::vector<std::int64_t> quad;
    for (VertexHandle v : o.quad_vertices(q)) quad.push_back(as_index(v));
    std::sort(quad.begin(), quad.end());
    p.other_boundary_faces.insert(quad);
    for (EdgeHandle e : o.quad_edges(q)) {
      std::vector<std::int64_t> edge{as_index(o.edge_vertices(e)[0]), as_index(o.edge_vertices(e)[1])};
      std::sort(edge.begin(), edge.end());
      p.other_boundary_faces.insert(edge);
    }
  }
}

Pattern make_pattern(std::string_view name) {
  Pattern p{make_bern_flip_side(name), {}, {}, {}, {}, {}, {}, {}};
  const HexTopology& t = p.side.topology();
  const std::size_t n = t.num_hexes();
  std::vector<bool> reached(n, false);
  p.order.push_back({0, 0, 0, 0});
  reached[0] = true;
  for (std::size_t i = 0; i < p.order.size(); ++i) {
    const HexHandle h(static_cast<std::uint32_t>(p.order[i].hex));
    for (int f = 0; f < num_faces; ++f) {
      const HexHandle other = t.other_hex(t.hex_quads(h)[f], h);
      if (!other.is_valid() || reached[other.index()]) continue;
      reached[other.index()] = true;
      p.order.push_back({other.index(), h.index(), f, t.local_face(other, t.hex_quads(h)[f])});
    }
  }
  std::set<VertexHandle> on_boundary;
  std::set<std::pair<VertexHandle, VertexHandle>> boundary_edges;
  for (QuadHandle q : t.quads()) {
    const auto [a, b] = t.quad_hexes(q);
    if (b.is_valid()) {
      p.shared.push_back({a.index(), b.index(), t.local_face(a, q), t.local_face(b, q)});
      continue;
    }
    p.boundary.emplace_back(a.index(), t.local_face(a, q));
    for (VertexHandle v : t.quad_vertices(q)) on_boundary.insert(v);
    for (EdgeHandle e : t.quad_edges(q)) {
      auto ends = t.edge_vertices(e);
      boundary_edges.insert(std::minmax(ends[0], ends[1]));
    }
  }
  for (VertexHandle v : t.vertices())
    if (!on_boundary.contains(v)) p.inner_vertices.push_back(v.index());
  for (EdgeHandle e : t.edges()) {
    auto ends = t.edge_vertices(e);
    if (!boundary_edges.contains(std::minmax(ends[0], ends[1])))
      p.inner_edges.push_back({ends[0].index(), ends[1].index()});
  }
  add_other_side(p, name);
  return p;
}

constexpr const char* not_a_place = "not-a-place";
constexpr const char* misfit = "misfit";

// One attempt to embed the pattern with hex 0 on `root` under symmetry `s0`.
class Embedding {
 public:
  Embedding(const Pattern& p, const HexTopology& t) : p_(p), t_(t) {}

  /// Maps the side's hexes and vertices from `root` under `s0`; false when they do not fit. The conditions
  /// on the place's surroundings are checked separately (surroundings_fit), once per set of hexes.
  bool run(HexHandle root, const CubeSymmetry& s0) {
    const std::size_t n = p_.order.size();
    hexes_.assign(n, HexHandle());
    symmetry_.assign(n, nullptr);
    vertices_.assign(p_.side.topology().num_vertices(), VertexHandle());
    used_.clear();
    used_hexes_.clear();
    used_.reserve(vertices_.size());
    used_hexes_.reserve(n);
    if (!place(0, root, s0)) return false;
    for (std::size_t i = 1; i < n; ++i) {
      const Pattern::Step& step = p_.order[i];
      const HexHandle parent = hexes_[step.parent];
      const QuadHandle quad = t_.hex_quads(parent)[symmetry_[step.parent]->face[step.parent_face]];
      const HexHandle next = t_.other_hex(quad, parent);
      if (!next.is_valid() || is_used(next)) return false;
      const CubeSymmetry* fit = nullptr;
      for (const CubeSymmetry& s : cube_symmetries()) {
        if (t_.hex_quads(next)[s.face[step.face]] != quad) continue;
        if (fits(step.hex, next, s)) {
          fit = &s;
          break;
        }
      }
      if (fit == nullptr || !place(step.hex, next, *fit)) return false;
    }
    return true;
  }

  /// Why the place's surroundings do not fit (the locality conditions above), or "" when they do; a place
  /// whose own quads do not match is "not-a-place" (the configuration does not occur there at all).
  /// Without `explain` a misfit is only "misfit" (no text is made: the search tries many embeddings).
  [[nodiscard]] std::string surroundings_misfit(bool explain) const { return inside_is_closed(explain); }

  [[nodiscard]] FlipPlace place_found(std::string_view side) const {
    return {std::string(side), hexes_, vertices_};
  }

 private:
  [[nodiscard]] bool fits(std::size_t k, HexHandle h, const CubeSymmetry& s) const {
    const auto corners = p_.side.topology().hex_vertices(HexHandle(static_cast<std::uint32_t>(k)));
    for (int c = 0; c < num_corners; ++c) {
      const VertexHandle mapped = vertices_[corners[c].index()];
      if (mapped.is_valid() && mapped != t_.hex_vertices(h)[s.corner[c]]) return false;
    }
    return true;
  }

  bool place(std::size_t k, HexHandle h, const CubeSymmetry& s) {
    const auto corners = p_.side.topology().hex_vertices(HexHandle(static_cast<std::uint32_t>(k)));
    for (int c = 0; c < num_corners; ++c) {
      const VertexHandle image = t_.hex_vertices(h)[s.corner[c]];
      VertexHandle& mapped = vertices_[corners[c].index()];
      if (mapped.is_valid()) {
        if (mapped != image) return false;
        continue;
      }
      const bool taken = std::find(used_.begin(), used_.end(), image) != used_.end();
      if (taken) return false;  // two side vertices on one mesh vertex
      used_.push_back(image);
      mapped = image;
    }
    hexes_[k] = h;
    symmetry_[k] = &s;
    used_hexes_.push_back(h);
    return true;
  }

  [[nodiscard]] bool is_used(HexHandle h) const {
    return std::find(used_hexes_.begin(), used_hexes_.end(), h) != used_hexes_.end();
  }

  [[nodiscard]] QuadHandle image_quad(std::size_t k, int face) const {
    return t_.hex_quads(hexes_[k])[symmetry_[k]->face[face]];
  }

  // Shared quads are shared, boundary quads lead out of the place, and nothing outside touches its inside.
  [[nodiscard]] std::string inside_is_closed(bool explain) const {
    for (const Pattern::SharedQuad& q : p_.shared)
      if (image_quad(q.a, q.face_a) != image_quad(q.b, q.face_b)) return not_a_place;
    for (const auto& [k, face] : p_.boundary) {
      const HexHandle across = t_.other_hex(image_quad(k, face), hexes_[k]);
      if (across.is_valid() && is_used(across)) return not_a_place;
    }
    for (std::uint32_t v : p_.inner_vertices)
      for (HexHandle h : t_.hexes_at_vertex(vertices_[v]))
        if (!is_used(h))
          return explain ? fmt::format("vertex {}, inside the place, is also a corner of hex {} outside it",
                                       vertices_[v].index(), h.index())
                         : misfit;
    for (const auto& [a, b] : p_.inner_edges)
      for (EdgeHandle e : t_.edges_at_vertex(vertices_[a])) {
        const auto ends = t_.edge_vertices(e);
        if (ends[0] != vertices_[b] && ends[1] != vertices_[b]) continue;
        for (QuadHandle q : t_.quads_at_edge(e))
          for (HexHandle h : t_.quad_hexes(q))
            if (h.is_valid() && !is_used(h))
              return explain ? fmt::format("edge {}, inside the place, is also an edge of hex {} outside it",
                                           e.index(), h.index())
                             : misfit;
      }
    return other_side_misfit(explain);
  }

  // Whether the other side, put in place, meets every hex around the place in one common face of both:
  // the vertices they share are none, one, or the corners of an edge or quad on the place's boundary.
  // (Otherwise the flip would leave two hexes meeting in more than one cell, or two edges on one pair of
  // vertices: the result would not be a cell complex.)
  [[nodiscard]] std::string other_side_misfit(bool explain) const {
    std::vector<std::pair<VertexHandle, std::int64_t>> on_boundary;  // mesh vertex -> this side's index
    std::vector<HexHandle> around;
    std::vector<std::int64_t> shared;
    std::vector<std::uint32_t> shared_vertices;
    for (const auto& corners : p_.other_hexes) {
      on_boundary.clear();
      for (std::int64_t c : corners)
        if (c >= 0) on_boundary.emplace_back(vertices_[static_cast<std::size_t>(c)], c);
      around.clear();
      for (const auto& [v, c] : on_boundary)
        for (HexHandle h : t_.hexes_at_vertex(v))
          if (!is_used(h)) around.push_back(h);
      std::sort(around.begin(), around.end());
      around.erase(std::unique(around.begin(), around.end()), around.end());
      for (HexHandle h : around) {
        shared.clear();
        shared_vertices.clear();
        for (VertexHandle v : t_.hex_vertices(h))
          for (const auto& [w, c] : on_boundary)
            if (w == v) {
              shared.push_back(c);
              shared_vertices.push_back(v.index());
            }
        if (shared.size() <= 1) continue;
        std::sort(shared.begin(), shared.end());
        if (!p_.other_boundary_faces.contains(shared)) {
          if (!explain) return misfit;
          std::sort(shared_vertices.begin(), shared_vertices.end());
          return fmt::format("the other side would meet hex {} in vertices {}, which are no common face of "
                             "both (the result would not be a cell complex)",
                             h.index(), fmt::join(shared_vertices, ", "));
        }
      }
    }
    return "";
  }

  const Pattern& p_;
  const HexTopology& t_;
  std::vector<HexHandle> hexes_;
  std::vector<const CubeSymmetry*> symmetry_;
  std::vector<VertexHandle> vertices_;
  // The mesh vertices and hexes used so far: a few dozen at most, so flat vectors (no allocation per try).
  std::vector<VertexHandle> used_;
  std::vector<HexHandle> used_hexes_;
};

// The hexes within `steps` quad-steps of `start`.
std::vector<HexHandle> hexes_near(const HexTopology& t, HexHandle start, std::size_t steps) {
  std::vector<HexHandle> found{start};
  std::unordered_set<HexHandle> seen{start};
  std::size_t begin = 0;
  for (std::size_t d = 0; d < steps; ++d) {
    const std::size_t end = found.size();
    for (std::size_t i = begin; i < end; ++i)
      for (QuadHandle q : t.hex_quads(found[i])) {
        const HexHandle other = t.other_hex(q, found[i]);
        if (other.is_valid() && seen.insert(other).second) found.push_back(other);
      }
    begin = end;
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

namespace {

// Every embedding of the side's hexes that includes `containing`, once per set of hexes: those whose
// surroundings fit as places, the others (where the configuration occurs but fails the locality
// conditions) with the reason.
void embeddings(const HexMesh& mesh, std::string_view side, std::span<const HexHandle> containing,
                std::vector<FlipPlace>& places, std::vector<RefusedFlipPlace>* refused,
                const ProgressCallback& progress = {}) {
  const Pattern pattern = make_pattern(side);
  const HexTopology& t = mesh.topology();
  std::vector<HexHandle> roots;
  if (containing.empty()) {
    for (HexHandle h : t.hexes()) roots.push_back(h);
  } else {
    for (HexHandle h : containing)
      if (!t.is_alive(h)) return;
    roots = hexes_near(t, containing.front(), pattern.order.size());
  }
  // A symmetry of the side gives the same set of hexes again: a set is a place when some embedding of it
  // fits, and refused when some embedding occurs there and none fits.
  std::set<std::vector<HexHandle>> placed;
  std::map<std::vector<HexHandle>, RefusedFlipPlace> misfits;
  Embedding embedding(pattern, t);
  std::vector<HexHandle> key;
  for (std::size_t r = 0; r < roots.size(); ++r) {
    if (progress && r % 4096 == 0) progress(static_cast<double>(r) / static_cast<double>(roots.size()));
    const HexHandle root = roots[r];
    for (const CubeSymmetry& s : cube_symmetries()) {
      if (!embedding.run(root, s)) continue;
      FlipPlace place = embedding.place_found(side);
      key = place.hexes;
      std::sort(key.begin(), key.end());
      const bool has_all = std::all_of(containing.begin(), containing.end(), [&](HexHandle h) {
        return std::binary_search(key.begin(), key.end(), h);
      });
      if (!has_all || placed.contains(key)) continue;
      // A reason is written once per refused set of hexes, and only when asked for.
      const bool explain = refused != nullptr && !misfits.contains(key);
      const std::string why = embedding.surroundings_misfit(explain);
      if (why == not_a_place) continue;
      if (why.empty()) {
        placed.insert(key);
        places.push_back(std::move(place));
      } else if (explain) {
        misfits.try_emplace(key, RefusedFlipPlace{std::move(place), why});
      }
    }
  }
  if (refused != nullptr)
    for (auto& [key, refusal] : misfits)
      if (!placed.contains(key)) refused->push_back(std::move(refusal));
  const auto by_smallest_hex = [](const FlipPlace& a, const FlipPlace& b) {
    return *std::min_element(a.hexes.begin(), a.hexes.end()) < *std::min_element(b.hexes.begin(), b.hexes.end());
  };
  std::stable_sort(places.begin(), places.end(), by_smallest_hex);
  if (refused != nullptr)
    std::stable_sort(refused->begin(), refused->end(),
                     [&](const RefusedFlipPlace& a, const RefusedFlipPlace& b) { return by_smallest_hex(a.place, b.place); });
}

}  // namespace

std::vector<FlipPlace> find_flip_places(const HexMesh& mesh, std::string_view side,
                                        std::span<const HexHandle> containing) {
  std::vector<FlipPlace> places;
  embeddings(mesh, side, containing, places, nullptr);
  return places;
}

FlipPlaces find_flip_places_and_refusals(const HexMesh& mesh, std::string_view side,
                                         std::span<const HexHandle> containing, const ProgressCallback& progress) {
  FlipPlaces found;
  embeddings(mesh, side, containing, found.places, &found.refused, progress);
  return found;
}

}  // namespace hexdual
