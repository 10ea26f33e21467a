#include "hexdual/topology/isomorphism.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {
namespace {

constexpr std::uint32_t unmapped = Handle<VertexTag>::invalid_index;

// ---- the cube's symmetry group --------------------------------------------------------------------------

constexpr std::array<std::array<int, 3>, 8> corner_xyz{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

int corner_at(const std::array<int, 3>& xyz) {
  for (int c = 0; c < 8; ++c)
    if (corner_xyz[c] == xyz) return c;
  return -1;
}

unsigned face_mask(int face) {
  unsigned mask = 0;
  for (int c : reference_hex::face_corners[face]) mask |= 1U << c;
  return mask;
}

// The symmetry x'_i = x_{axes[i]} xor flip_i, with its action on faces.
CubeSymmetry symmetry_of(const std::array<int, 3>& axes, bool odd_permutation, int flips) {
  CubeSymmetry s;
  for (int c = 0; c < 8; ++c) {
    std::array<int, 3> xyz{};
    for (int i = 0; i < 3; ++i) xyz[i] = corner_xyz[c][axes[i]] ^ ((flips >> i) & 1);
    s.corner[c] = static_cast<std::int8_t>(corner_at(xyz));
  }
  for (int f = 0; f < 6; ++f) {
    unsigned image = 0;
    for (int c : reference_hex::face_corners[f]) image |= 1U << s.corner[c];
    for (int g = 0; g < 6; ++g)
      if (face_mask(g) == image) s.face[f] = static_cast<std::int8_t>(g);
  }
  s.proper = odd_permutation == (std::popcount(static_cast<unsigned>(flips)) % 2 == 1);
  return s;
}

std::array<CubeSymmetry, 48> make_cube_symmetries() {
  // The six axis permutations, the identity first, each with its parity.
  constexpr std::array<std::array<int, 3>, 6> permutations{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}}};
  std::array<CubeSymmetry, 48> all;
  int proper = 0;
  int improper = 24;
  for (int p = 0; p < 6; ++p)
    for (int flips = 0; flips < 8; ++flips) {
      const CubeSymmetry s = symmetry_of(permutations[p], p >= 3, flips);
      all[s.proper ? proper++ : improper++] = s;
    }
  return all;
}

const std::array<CubeSymmetry, 48>& symmetry_table() {
  static const std::array<CubeSymmetry, 48> table = make_cube_symmetries();
  return table;
}

std::span<const CubeSymmetry> allowed_symmetries(bool preserve_orientation) {
  return std::span<const CubeSymmetry>(symmetry_table().data(), preserve_orientation ? 24 : 48);
}

// ---- quad cycles ----------------------------------------------------------------------------------------

// How quad a's vertex cycle sits in quad b's: a's vertex i is b's vertex start + step * i (mod 4).
struct CycleMatch {
  int start = 0;
  int step = 1;
  /// The side of b that a's side i (vertex i to i+1) lands on.
  [[nodiscard]] int side(int i) const { return step > 0 ? (start + i) % 4 : (start - i + 7) % 4; }
};

std::optional<CycleMatch> match_cycles(const std::array<std::uint32_t, 4>& images, const std::array<VertexHandle, 4>& b) {
  for (int start = 0; start < 4; ++start) {
    if (b[start].index() != images[0]) continue;
    for (int step : {1, 3}) {
      bool all = true;
      for (int i = 1; i < 4 && all; ++i) all = b[(start + step * i) % 4].index() == images[i];
      if (all) return CycleMatch{start, step == 1 ? 1 : -1};
    }
    return std::nullopt;
  }
  return std::nullopt;
}

std::array<HexHandle, 2> live_quad_hexes(const HexTopology& t, QuadHandle q) {
  std::array<HexHandle, 2> hexes = t.quad_hexes(q);
  if (!hexes[0].is_valid()) std::swap(hexes[0], hexes[1]);
  return hexes;
}

// ---- invariants -----------------------------------------------------------------------------------------

struct Invariants {
  std::vector<std::uint32_t> vertex_degree;  // edges at each vertex
  std::vector<std::uint32_t> edge_valence;   // quads at each edge
  std::vector<std::uint64_t> hex_signature;  // a key preserved by every isomorphism
};

std::uint64_t signature_of(const HexTopology& t, const Invariants& inv, HexHandle h) {
  std::uint64_t boundary_faces = 0;
  std::uint64_t valence_sum = 0;
  std::uint64_t degree_sum = 0;
  std::array<HexHandle, 6> neighbours{};
  int distinct = 0;
  for (QuadHandle q : t.hex_quads(h)) {
    const HexHandle other = t.other_hex(q, h);
    if (!other.is_valid()) ++boundary_faces;
    else if (std::find(neighbours.begin(), neighbours.begin() + distinct, other) == neighbours.begin() + distinct)
      neighbours[distinct++] = other;
    for (EdgeHandle e : t.quad_edges(q)) valence_sum += inv.edge_valence[e.index()];
  }
  for (VertexHandle v : t.hex_vertices(h)) degree_sum += inv.vertex_degree[v.index()];
  return boundary_faces | std::uint64_t(distinct) << 3 | std::min<std::uint64_t>(valence_sum, 0xFFFFFF) << 6 |
         std::min<std::uint64_t>(degree_sum, 0xFFFFFFFF) << 30;
}

Invariants invariants_of(const HexTopology& t) {
  Invariants inv;
  inv.vertex_degree.assign(t.vertex_capacity(), 0);
  inv.edge_valence.assign(t.edge_capacity(), 0);
  inv.hex_signature.assign(t.hex_capacity(), 0);
  for (EdgeHandle e : t.edges())
    for (VertexHandle v : t.edge_vertices(e)) ++inv.vertex_degree[v.index()];
  for (QuadHandle q : t.quads())
    for (EdgeHandle e : t.quad_edges(q)) ++inv.edge_valence[e.index()];
  for (HexHandle h : t.hexes()) inv.hex_signature[h.index()] = signature_of(t, inv, h);
  return inv;
}

template <class H, class Value>
std::vector<Value> sorted_live_values(const std::vector<Value>& values, HandleRange<H, HexTopology> range) {
  std::vector<Value> out;
  for (H h : range) out.push_back(values[h.index()]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> sorted_quad_hex_counts(const HexTopology& t) {
  std::vector<int> out;
  for (QuadHandle q : t.quads()) out.push_back(t.num_quad_hexes(q));
  std::sort(out.begin(), out.end());
  return out;
}

bool same_invariants(const HexTopology& a, const Invariants& ia, const HexTopology& b, const Invariants& ib) {
  if (a.num_vertices() != b.num_vertices() || a.num_edges() != b.num_edges() || a.num_quads() != b.num_quads() ||
      a.num_hexes() != b.num_hexes())
    return false;
  return sorted_live_values(ia.vertex_degree, a.vertices()) == sorted_live_values(ib.vertex_degree, b.vertices()) &&
         sorted_live_values(ia.edge_valence, a.edges()) == sorted_live_values(ib.edge_valence, b.edges()) &&
         sorted_quad_hex_counts(a) == sorted_quad_hex_counts(b) &&
         sorted_live_values(ia.hex_signature, a.hexes()) == sorted_live_values(ib.hex_signature, b.hexes());
}

// ---- the search -----------------------------------------------------------------------------------------

enum Kind : std::uint32_t { vertex_kind = 0, edge_kind = 1, quad_kind = 2, hex_kind = 3 };

// Seed-and-propagate with backtracking. The maps are plain index arrays in both directions and every
// assignment is logged on a trail, so an attempt is undone by popping the trail: nothing is allocated
// while an attempt propagates.
class Matcher {
 public:
  Matcher(const HexTopology& a, const HexTopology& b, const IsomorphismOptions& options)
      : a_(a), b_(b), options_(options), symmetries_(allowed_symmetries(options.preserve_orientation)) {}

  std::optional<IsomorphismMap> run() {
    inv_a_ = invariants_of(a_);
    inv_b_ = invariants_of(b_);
    if (!same_invariants(a_, inv_a_, b_, inv_b_)) return std::nullopt;
    allocate_maps();
    if (!fix_vertices()) return std::nullopt;
    collect_units();
    if (!search()) return std::nullopt;
    return std::move(result_);
  }

 private:
  // ---- maps and trail ---------------------------------------------------------------------------------
  void allocate_maps() {
    const std::array<std::uint32_t, 4> capacity_a{a_.vertex_capacity(), a_.edge_capacity(), a_.quad_capacity(), a_.hex_capacity()};
    const std::array<std::uint32_t, 4> capacity_b{b_.vertex_capacity(), b_.edge_capacity(), b_.quad_capacity(), b_.hex_capacity()};
    for (int k = 0; k < 4; ++k) {
      forward_[k].assign(capacity_a[k], unmapped);
      backward_[k].assign(capacity_b[k], unmapped);
    }
    trail_.reserve(a_.num_vertices() + a_.num_edges() + a_.num_quads() + a_.num_hexes());
    pending_quads_.reserve(a_.num_quads());
  }

  [[nodiscard]] std::uint32_t image(Kind kind, std::uint32_t x) const { return forward_[kind][x]; }
  [[nodiscard]] bool is_mapped(Kind kind, std::uint32_t x) const { return forward_[kind][x] != unmapped; }
  [[nodiscard]] bool is_taken(Kind kind, std::uint32_t y) const { return backward_[kind][y] != unmapped; }

  bool assign(Kind kind, std::uint32_t x, std::uint32_t y) {
    std::uint32_t& to = forward_[kind][x];
    if (to == y) return true;
    std::uint32_t& from = backward_[kind][y];
    if (to != unmapped || from != unmapped) return false;
    to = y;
    from = x;
    trail_.push_back(std::uint64_t{kind} << 32 | x);
    return true;
  }

  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      const std::uint64_t entry = trail_.back();
      trail_.pop_back();
      const auto kind = static_cast<Kind>(entry >> 32);
      const auto x = static_cast<std::uint32_t>(entry);
      backward_[kind][forward_[kind][x]] = unmapped;
      forward_[kind][x] = unmapped;
    }
    pending_quads_.clear();
  }

  bool fix_vertices() {
    for (const auto& [va, vb] : options_.fixed_vertices) {
      if (!a_.is_alive(va) || !b_.is_alive(vb))
        throw std::invalid_argument("find_isomorphism: fixed vertex pair (" + std::to_string(va.index()) + ", " +
                                    std::to_string(vb.index()) + ") names a vertex that is not live");
      if (inv_a_.vertex_degree[va.index()] != inv_b_.vertex_degree[vb.index()]) return false;
      if (!assign(vertex_kind, va.index(), vb.index())) return false;
    }
    return true;
  }

  // ---- forced assignments -----------------------------------------------------------------------------
  // Quad q onto q2; q's vertices must already be mapped. Maps its edges and queues it for its hexes.
  bool assign_quad(QuadHandle q, QuadHandle q2) {
    if (a_.num_quad_hexes(q) != b_.num_quad_hexes(q2)) return false;
    if (image(quad_kind, q.index()) == q2.index()) return true;
    if (!assign(quad_kind, q.index(), q2.index())) return false;
    std::array<std::uint32_t, 4> images{};
    for (int i = 0; i < 4; ++i) images[i] = image(vertex_kind, a_.quad_vertex(q, i).index());
    const std::optional<CycleMatch> match = match_cycles(images, b_.quad_vertices(q2));
    if (!match) return false;
    const auto edges_a = a_.quad_edges(q);
    const auto edges_b = b_.quad_edges(q2);
    for (int i = 0; i < 4; ++i)
      if (!assign(edge_kind, edges_a[i].index(), edges_b[match->side(i)].index())) return false;
    pending_quads_.push_back(q.index());
    return true;
  }

  bool assign_hex(HexHandle h, HexHandle h2, const CubeSymmetry& s) {
    const auto corners_a = a_.hex_vertices(h);
    const auto corners_b = b_.hex_vertices(h2);
    if (!assign(hex_kind, h.index(), h2.index())) return false;
    for (int c = 0; c < 8; ++c)
      if (!assign(vertex_kind, corners_a[c].index(), corners_b[s.corner[c]].index())) return false;
    const auto quads_a = a_.hex_quads(h);
    const auto quads_b = b_.hex_quads(h2);
    for (int f = 0; f < 6; ++f)
      if (!assign_quad(quads_a[f], quads_b[s.face[f]])) return false;
    return true;
  }

  // The symmetry that takes hex h onto h2 given the images of the corners of h's face on quad q.
  const CubeSymmetry* induced_symmetry(HexHandle h, QuadHandle q, HexHandle h2) const {
    const int face = a_.local_face(h, q);
    if (face < 0) return nullptr;
    const auto corners_a = a_.hex_vertices(h);
    const auto corners_b = b_.hex_vertices(h2);
    std::array<int, 4> targets{};
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t y = image(vertex_kind, corners_a[reference_hex::face_corners[face][k]].index());
      targets[k] = -1;
      for (int c = 0; c < 8; ++c)
        if (corners_b[c].index() == y) targets[k] = c;
      if (targets[k] < 0) return nullptr;
    }
    for (const CubeSymmetry& s : symmetries_) {
      bool fits = true;
      for (int k = 0; k < 4 && fits; ++k) fits = s.corner[reference_hex::face_corners[face][k]] == targets[k];
      if (fits) return &s;
    }
    return nullptr;
  }

  // Across each queued quad the other hex is forced; map it, which queues its quads in turn.
  bool propagate() {
    while (!pending_quads_.empty()) {
      const QuadHandle q(pending_quads_.back());
      pending_quads_.pop_back();
      const QuadHandle q2(image(quad_kind, q.index()));
      const auto hexes_a = live_quad_hexes(a_, q);
      const auto hexes_b = live_quad_hexes(b_, q2);
      if (!hexes_a[1].is_valid()) {
        if (hexes_a[0].is_valid() && is_mapped(hex_kind, hexes_a[0].index()) &&
            image(hex_kind, hexes_a[0].index()) != hexes_b[0].index())
          return false;
        continue;
      }
      for (int side = 0; side < 2; ++side) {
        const HexHandle known = hexes_a[side];
        const HexHandle other = hexes_a[1 - side];
        if (!is_mapped(hex_kind, known.index())) continue;
        const std::uint32_t known_image = image(hex_kind, known.index());
        if (known_image != hexes_b[0].index() && known_image != hexes_b[1].index()) return false;
        const HexHandle target = known_image == hexes_b[0].index() ? hexes_b[1] : hexes_b[0];
        if (is_mapped(hex_kind, other.index())) {
          if (image(hex_kind, other.index()) != target.index()) return false;
          continue;
        }
        const CubeSymmetry* s = induced_symmetry(other, q, target);
        if (s == nullptr || !assign_hex(other, target, *s)) return false;
      }
    }
    return true;
  }

  // ---- units of the search: hex components, hexless quads, quadless edges ---------------------------
  void collect_units() {
    std::vector<std::uint8_t> seen(a_.hex_capacity(), 0);
    for (HexHandle start : a_.hexes()) {
      if (seen[start.index()]) continue;
      component_start_.push_back(static_cast<std::uint32_t>(component_hexes_.size()));
      seen[start.index()] = 1;
      std::size_t head = component_hexes_.size();
      component_hexes_.push_back(start.index());
      while (head < component_hexes_.size()) {
        const HexHandle h(component_hexes_[head++]);
        for (QuadHandle q : a_.hex_quads(h)) {
          const HexHandle other = a_.other_hex(q, h);
          if (other.is_valid() && !seen[other.index()]) {
            seen[other.index()] = 1;
            component_hexes_.push_back(other.index());
          }
        }
      }
    }
    component_start_.push_back(static_cast<std::uint32_t>(component_hexes_.size()));
    for (HexHandle h : b_.hexes()) b_hexes_by_signature_.emplace_back(inv_b_.hex_signature[h.index()], h.index());
    std::sort(b_hexes_by_signature_.begin(), b_hexes_by_signature_.end());
    for (QuadHandle q : a_.quads())
      if (a_.num_quad_hexes(q) == 0) hexless_quads_a_.push_back(q);
    for (QuadHandle q : b_.quads())
      if (b_.num_quad_hexes(q) == 0) hexless_quads_b_.push_back(q);
    for (EdgeHandle e : a_.edges())
      if (inv_a_.edge_valence[e.index()] == 0) quadless_edges_a_.push_back(e);
    for (EdgeHandle e : b_.edges())
      if (inv_b_.edge_valence[e.index()] == 0) quadless_edges_b_.push_back(e);
  }

  [[nodiscard]] std::span<const std::uint32_t> component(std::size_t c) const {
    return std::span<const std::uint32_t>(component_hexes_).subspan(component_start_[c], component_start_[c + 1] - component_start_[c]);
  }

  [[nodiscard]] std::span<const std::pair<std::uint64_t, std::uint32_t>> b_hexes_with_signature(std::uint64_t key) const {
    const auto range = std::equal_range(b_hexes_by_signature_.begin(), b_hexes_by_signature_.end(), std::pair{key, 0U},
                                        [](const auto& x, const auto& y) { return x.first < y.first; });
    return {range.first, range.second};
  }

  bool search() {
    if (const std::size_t c = next_component(); c != no_unit) return match_component(c);
    if (const std::size_t q = next_hexless_quad(); q != no_unit) return match_hexless_quad(hexless_quads_a_[q]);
    if (const std::size_t e = next_quadless_edge(); e != no_unit) return match_quadless_edge(quadless_edges_a_[e]);
    return finish();
  }

  static constexpr std::size_t no_unit = static_cast<std::size_t>(-1);

  // The first unmapped component touching a mapped vertex, else the first unmapped component.
  std::size_t next_component() const {
    std::size_t first = no_unit;
    for (std::size_t c = 0; c + 1 < component_start_.size(); ++c) {
      if (is_mapped(hex_kind, component(c)[0])) continue;
      if (first == no_unit) first = c;
      if (anchor_of(c).hex != unmapped) return c;
    }
    return first;
  }

  struct Anchor {
    std::uint32_t hex = unmapped;
    int corner = -1;
  };

  // A hex of component c with a mapped corner, if any.
  Anchor anchor_of(std::size_t c) const {
    for (std::uint32_t h : component(c)) {
      const auto corners = a_.hex_vertices(HexHandle(h));
      for (int k = 0; k < 8; ++k)
        if (is_mapped(vertex_kind, corners[k].index())) return {h, k};
    }
    return {};
  }

  // The hex of component c whose signature is rarest in b.
  std::uint32_t rarest_hex(std::size_t c) const {
    std::uint32_t best = component(c)[0];
    std::size_t best_count = static_cast<std::size_t>(-1);
    for (std::uint32_t h : component(c)) {
      const std::size_t count = b_hexes_with_signature(inv_a_.hex_signature[h]).size();
      if (count < best_count) {
        best = h;
        best_count = count;
      }
    }
    return best;
  }

  bool try_hex(HexHandle h, HexHandle h2, const CubeSymmetry& s) {
    const std::size_t mark = trail_.size();
    if (assign_hex(h, h2, s) && propagate() && search()) return true;
    undo(mark);
    return false;
  }

  bool match_component(std::size_t c) {
    const Anchor anchor = anchor_of(c);
    if (anchor.hex != unmapped) {
      const HexHandle h(anchor.hex);
      const VertexHandle target(image(vertex_kind, a_.hex_vertices(h)[anchor.corner].index()));
      for (HexHandle h2 : b_.hexes_at_vertex(target)) {
        if (is_taken(hex_kind, h2.index()) || inv_b_.hex_signature[h2.index()] != inv_a_.hex_signature[h.index()]) continue;
        for (const CubeSymmetry& s : symmetries_)
          if (b_.hex_vertices(h2)[s.corner[anchor.corner]] == target && try_hex(h, h2, s)) return true;
      }
      return false;
    }
    const HexHandle h(rarest_hex(c));
    for (const auto& [key, candidate] : b_hexes_with_signature(inv_a_.hex_signature[h.index()])) {
      if (is_taken(hex_kind, candidate)) continue;
      for (const CubeSymmetry& s : symmetries_)
        if (try_hex(h, HexHandle(candidate), s)) return true;
    }
    return false;
  }

  // The unmapped hexless quad with the most mapped vertices (the most constrained).
  std::size_t next_hexless_quad() const {
    std::size_t best = no_unit;
    int best_mapped = -1;
    for (std::size_t i = 0; i < hexless_quads_a_.size(); ++i) {
      const QuadHandle q = hexless_quads_a_[i];
      if (is_mapped(quad_kind, q.index())) continue;
      int mapped = 0;
      for (int k = 0; k < 4; ++k) mapped += is_mapped(vertex_kind, a_.quad_vertex(q, k).index());
      if (mapped > best_mapped) {
        best = i;
        best_mapped = mapped;
      }
    }
    return best;
  }

  std::vector<QuadHandle> hexless_candidates(QuadHandle q) const {
    for (EdgeHandle e : a_.quad_edges(q))
      if (is_mapped(edge_kind, e.index())) return b_.quads_at_edge(EdgeHandle(image(edge_kind, e.index()))).to_vector();
    return hexless_quads_b_;
  }

  bool match_hexless_quad(QuadHandle q) {
    for (QuadHandle q2 : hexless_candidates(q)) {
      if (is_taken(quad_kind, q2.index()) || b_.num_quad_hexes(q2) != 0) continue;
      const std::array<VertexHandle, 4> corners_b = b_.quad_vertices(q2);
      for (int start = 0; start < 4; ++start)
        for (int step : {1, 3}) {
          const std::size_t mark = trail_.size();
          bool fits = true;
          for (int i = 0; i < 4 && fits; ++i)
            fits = assign(vertex_kind, a_.quad_vertex(q, i).index(), corners_b[(start + step * i) % 4].index());
          if (fits && assign_quad(q, q2) && propagate() && search()) return true;
          undo(mark);
        }
    }
    return false;
  }

  std::size_t next_quadless_edge() const {
    std::size_t best = no_unit;
    int best_mapped = -1;
    for (std::size_t i = 0; i < quadless_edges_a_.size(); ++i) {
      const EdgeHandle e = quadless_edges_a_[i];
      if (is_mapped(edge_kind, e.index())) continue;
      int mapped = 0;
      for (VertexHandle v : a_.edge_vertices(e)) mapped += is_mapped(vertex_kind, v.index());
      if (mapped > best_mapped) {
        best = i;
        best_mapped = mapped;
      }
    }
    return best;
  }

  std::vector<EdgeHandle> quadless_candidates(EdgeHandle e) const {
    for (VertexHandle v : a_.edge_vertices(e))
      if (is_mapped(vertex_kind, v.index())) return b_.edges_at_vertex(VertexHandle(image(vertex_kind, v.index()))).to_vector();
    return quadless_edges_b_;
  }

  bool match_quadless_edge(EdgeHandle e) {
    const auto ends_a = a_.edge_vertices(e);
    for (EdgeHandle e2 : quadless_candidates(e)) {
      if (is_taken(edge_kind, e2.index()) || inv_b_.edge_valence[e2.index()] != 0) continue;
      const auto ends_b = b_.edge_vertices(e2);
      for (int flip = 0; flip < 2; ++flip) {
        const std::size_t mark = trail_.size();
        if (assign(vertex_kind, ends_a[0].index(), ends_b[flip].index()) &&
            assign(vertex_kind, ends_a[1].index(), ends_b[1 - flip].index()) &&
            assign(edge_kind, e.index(), e2.index()) && search())
          return true;
        undo(mark);
      }
    }
    return false;
  }

  // Everything with an edge is mapped; the isolated vertices left on both sides are interchangeable.
  bool finish() {
    const std::size_t mark = trail_.size();
    auto next_b = b_.vertices().begin();
    for (VertexHandle v : a_.vertices()) {
      if (is_mapped(vertex_kind, v.index())) continue;
      while (next_b != b_.vertices().end() && is_taken(vertex_kind, (*next_b).index())) ++next_b;
      if (next_b == b_.vertices().end() || !assign(vertex_kind, v.index(), (*next_b).index())) {
        undo(mark);
        return false;
      }
    }
    IsomorphismMap map = current_map();
    if (!is_isomorphism(a_, b_, map, options_)) {
      undo(mark);
      return false;
    }
    result_ = std::move(map);
    return true;
  }

  template <class H>
  std::vector<H> handles_of(Kind kind) const {
    std::vector<H> out(forward_[kind].size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = H(forward_[kind][i]);
    return out;
  }

  IsomorphismMap current_map() const {
    return {handles_of<VertexHandle>(vertex_kind), handles_of<EdgeHandle>(edge_kind), handles_of<QuadHandle>(quad_kind),
            handles_of<HexHandle>(hex_kind)};
  }

  const HexTopology& a_;
  const HexTopology& b_;
  const IsomorphismOptions& options_;
  std::span<const CubeSymmetry> symmetries_;
  Invariants inv_a_;
  Invariants inv_b_;
  std::array<std::vector<std::uint32_t>, 4> forward_;
  std::array<std::vector<std::uint32_t>, 4> backward_;
  std::vector<std::uint64_t> trail_;
  std::vector<std::uint32_t> pending_quads_;
  std::vector<std::uint32_t> component_hexes_;   // a's hexes, component by component
  std::vector<std::uint32_t> component_start_;   // offsets into component_hexes_, one past the end last
  std::vector<std::pair<std::uint64_t, std::uint32_t>> b_hexes_by_signature_;
  std::vector<QuadHandle> hexless_quads_a_;
  std::vector<QuadHandle> hexless_quads_b_;
  std::vector<EdgeHandle> quadless_edges_a_;
  std::vector<EdgeHandle> quadless_edges_b_;
  std::optional<IsomorphismMap> result_;
};

// ---- the independent check ------------------------------------------------------------------------------

template <class H>
bool is_bijection(const HexTopology& b, const std::vector<H>& map, HandleRange<H, HexTopology> live_a,
                  std::uint32_t capacity_a, std::uint32_t capacity_b, std::size_t count_a, std::size_t count_b) {
  if (map.size() < capacity_a || count_a != count_b) return false;
  std::vector<std::uint8_t> hit(capacity_b, 0);
  for (H x : live_a) {
    const H y = map[x.index()];
    if (!b.is_alive(y) || hit[y.index()]) return false;
    hit[y.index()] = 1;
  }
  return true;
}

bool edges_preserved(const HexTopology& a, const HexTopology& b, const IsomorphismMap& m) {
  for (EdgeHandle e : a.edges()) {
    const auto ends = a.edge_vertices(e);
    const auto image = b.edge_vertices(m(e));
    const VertexHandle x = m(ends[0]);
    const VertexHandle y = m(ends[1]);
    if (!((x == image[0] && y == image[1]) || (x == image[1] && y == image[0]))) return false;
  }
  return true;
}

bool quads_preserved(const HexTopology& a, const HexTopology& b, const IsomorphismMap& m) {
  for (QuadHandle q : a.quads()) {
    const QuadHandle q2 = m(q);
    std::array<std::uint32_t, 4> images{};
    for (int i = 0; i < 4; ++i) images[i] = m(a.quad_vertex(q, i)).index();
    const std::optional<CycleMatch> match = match_cycles(images, b.quad_vertices(q2));
    if (!match) return false;
    for (int i = 0; i < 4; ++i)
      if (m(a.quad_edges(q)[i]) != b.quad_edges(q2)[match->side(i)]) return false;
  }
  return true;
}

bool hex_matches(const HexTopology& a, const HexTopology& b, const IsomorphismMap& m, HexHandle h, const CubeSymmetry& s) {
  const HexHandle h2 = m(h);
  for (int c = 0; c < 8; ++c)
    if (m(a.hex_vertices(h)[c]) != b.hex_vertices(h2)[s.corner[c]]) return false;
  for (int f = 0; f < 6; ++f)
    if (m(a.hex_quads(h)[f]) != b.hex_quads(h2)[s.face[f]]) return false;
  return true;
}

bool hexes_preserved(const HexTopology& a, const HexTopology& b, const IsomorphismMap& m, bool preserve_orientation) {
  const std::span<const CubeSymmetry> symmetries = allowed_symmetries(preserve_orientation);
  for (HexHandle h : a.hexes())
    if (std::none_of(symmetries.begin(), symmetries.end(), [&](const CubeSymmetry& s) { return hex_matches(a, b, m, h, s); }))
      return false;
  return true;
}

}  // namespace

std::span<const CubeSymmetry, 48> cube_symmetries() { return std::span<const CubeSymmetry, 48>(symmetry_table()); }

std::optional<IsomorphismMap> find_isomorphism(const HexTopology& a, const HexTopology& b, const IsomorphismOptions& options) {
  return Matcher(a, b, options).run();
}

bool is_isomorphism(const HexTopology& a, const HexTopology& b, const IsomorphismMap& map, const IsomorphismOptions& options) {
  // Bijections first, so that every image below is a live entity of b; downward incidences then imply upward.
  if (!is_bijection(b, map.vertices, a.vertices(), a.vertex_capacity(), b.vertex_capacity(), a.num_vertices(), b.num_vertices()) ||
      !is_bijection(b, map.edges, a.edges(), a.edge_capacity(), b.edge_capacity(), a.num_edges(), b.num_edges()) ||
      !is_bijection(b, map.quads, a.quads(), a.quad_capacity(), b.quad_capacity(), a.num_quads(), b.num_quads()) ||
      !is_bijection(b, map.hexes, a.hexes(), a.hex_capacity(), b.hex_capacity(), a.num_hexes(), b.num_hexes()))
    return false;
  for (const auto& [va, vb] : options.fixed_vertices)
    if (!a.is_alive(va) || map(va) != vb) return false;
  return edges_preserved(a, b, map) && quads_preserved(a, b, map) && hexes_preserved(a, b, map, options.preserve_orientation);
}

}  // namespace hexdual
