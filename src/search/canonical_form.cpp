#include "hexdual/search/canonical_form.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/isomorphism.h"

namespace hexdual {
namespace {

constexpr std::uint32_t unset = 0xFFFFFFFFU;
// Letters of the word: an entity already numbered is written as its number (below 2^24); a new quad or edge
// as new_entity; a new vertex as new_entity plus its label, free vertices last so that a walk that starts
// at labelled vertices wins early.
constexpr std::uint32_t new_entity = 0x80000000U;
constexpr std::uint32_t label_limit = 1U << 20;
constexpr std::uint32_t free_vertex_letter = new_entity + label_limit;

// The symmetry tables the walk needs: for symmetry s, the local corner at each canonical position and the
// local face on each canonical face; and the frame forced on a hex entered through its local face f whose
// corner face_corners[f][start] carries the least number, the next one in direction `dir`.
struct FrameTables {
  std::array<std::array<std::int8_t, 8>, 48> corner_at{};
  std::array<std::array<std::int8_t, 6>, 48> face_at{};
  std::array<std::array<std::array<std::int8_t, 2>, 4>, 6> entered{};
};

FrameTables make_frame_tables() {
  FrameTables t;
  const auto symmetries = cube_symmetries();
  for (int s = 0; s < 48; ++s) {
    for (int c = 0; c < 8; ++c) t.corner_at[s][symmetries[s].corner[c]] = static_cast<std::int8_t>(c);
    for (int f = 0; f < 6; ++f) t.face_at[s][symmetries[s].face[f]] = static_cast<std::int8_t>(f);
  }
  for (int f = 0; f < 6; ++f)
    for (int start = 0; start < 4; ++start)
      for (int d = 0; d < 2; ++d) {
        const int step = d == 0 ? 1 : 3;
        t.entered[f][start][d] = -1;
        for (int s = 0; s < 48; ++s) {
          bool fits = symmetries[s].face[f] == 0;
          for (int i = 0; i < 4 && fits; ++i)
            fits = symmetries[s].corner[reference_hex::face_corners[f][(start + step * i) % 4]] ==
                   reference_hex::face_corners[0][i];
          if (fits) {
            t.entered[f][start][d] = static_cast<std::int8_t>(s);
            break;
          }
        }
      }
  return t;
}

const FrameTables& frame_tables() {
  static const FrameTables tables = make_frame_tables();
  return tables;
}

}  // namespace

// One canonisation: the numbering of a walk in progress, the word it writes, and the least word so far.
struct CanonicalFormer::Walk {
  enum Kind : std::uint32_t { vertex_kind = 0, edge_kind = 1, quad_kind = 2, hex_kind = 3 };

  const HexTopology& t;
  std::span<const std::uint32_t> labels;
  CanonicalFormer& scratch;
  const FrameTables& tables = frame_tables();
  std::vector<std::uint32_t> word{};
  std::vector<std::uint32_t> best{};
  std::vector<std::uint32_t> order{};  // hexes in the order the walk numbers them
  std::uint32_t vertices = 0, edges = 0, quads = 0;
  bool less = false;           // the word so far is already below best's prefix
  std::size_t best_updates = 0;
  std::size_t header = 0;

  std::vector<std::uint32_t>& number(Kind kind) {
    switch (kind) {
      case vertex_kind: return scratch.vertex_number_;
      case edge_kind: return scratch.edge_number_;
      case quad_kind: return scratch.quad_number_;
      default: return scratch.hex_frame_;
    }
  }

  void set(Kind kind, std::uint32_t index, std::uint32_t value) {
    number(kind)[index] = value;
    scratch.trail_.push_back(kind << 30 | index);
  }

  // Appends a letter; false when the word has become larger than the best one (the walk is dropped).
  bool emit(std::uint32_t letter) {
    if (!less && !best.empty()) {
      const std::uint32_t rival = best[word.size()];
      if (letter > rival) return false;
      if (letter < rival) less = true;
    }
    word.push_back(letter);
    return true;
  }

  std::uint32_t vertex_letter(VertexHandle v) {
    std::uint32_t& n = scratch.vertex_number_[v.index()];
    if (n != unset) return n;
    set(vertex_kind, v.index(), vertices++);
    const std::uint32_t label = v.index() < labels.size() ? labels[v.index()] : 0;
    return label == 0 ? free_vertex_letter : new_entity + label;
  }

  bool emit_quad(HexHandle h, int local_face, int canonical_face, const std::array<std::int8_t, 8>& corner_at) {
    const QuadHandle q = t.hex_quads(h)[local_face];
    if (const std::uint32_t n = scratch.quad_number_[q.index()]; n != unset) return emit(n);
    set(quad_kind, q.index(), quads++);
    if (!emit(new_entity)) return false;
    // The quad's edges in the order of the canonical face's corner cycle.
    const auto corners = t.hex_vertices(h);
    std::array<VertexHandle, 4> cycle;
    for (int i = 0; i < 4; ++i) cycle[i] = corners[corner_at[reference_hex::face_corners[canonical_face][i]]];
    int j = 0;
    while (t.quad_vertex(q, j) != cycle[0]) ++j;
    const bool forward = t.quad_vertex(q, (j + 1) % 4) == cycle[1];
    const auto quad_edges = t.quad_edges(q);
    for (int i = 0; i < 4; ++i) {
      const EdgeHandle e = quad_edges[forward ? (j + i) % 4 : (j - i + 7) % 4];
      std::uint32_t letter = scratch.edge_number_[e.index()];
      if (letter == unset) {
        set(edge_kind, e.index(), edges++);
        letter = new_entity;
      }
      if (!emit(letter)) return false;
    }
    return true;
  }

  // The frame forced on hex `next` entered through quad q, whose corners are all numbered already.
  std::uint32_t entered_frame(HexHandle next, QuadHandle q) const {
    const int face = t.local_face(next, q);
    const auto corners = t.hex_vertices(next);
    std::array<std::uint32_t, 4> n{};
    for (int i = 0; i < 4; ++i) n[i] = scratch.vertex_number_[corners[reference_hex::face_corners[face][i]].index()];
    const int start = static_cast<int>(std::min_element(n.begin(), n.end()) - n.begin());
    const int d = n[(start + 1) % 4] < n[(start + 3) % 4] ? 0 : 1;
    return static_cast<std::uint32_t>(tables.entered[face][start][d]);
  }

  bool process(HexHandle h) {
    const std::uint32_t s = scratch.hex_frame_[h.index()];
    const auto& corner_at = tables.corner_at[s];
    const auto& face_at = tables.face_at[s];
    const auto corners = t.hex_vertices(h);
    for (int p = 0; p < 8; ++p)
      if (!emit(vertex_letter(corners[corner_at[p]]))) return false;
    for (int f = 0; f < 6; ++f)
      if (!emit_quad(h, face_at[f], f, corner_at)) return false;
    for (int f = 0; f < 6; ++f) {
      const QuadHandle q = t.hex_quads(h)[face_at[f]];
      const HexHandle next = t.other_hex(q, h);
      if (!next.is_valid() || scratch.hex_frame_[next.index()] != unset) continue;
      set(hex_kind, next.index(), entered_frame(next, q));
      order.push_back(next.index());
    }
    return true;
  }

  void check_complete() const {
    if (vertices == t.num_vertices() && edges == t.num_edges() && quads == t.num_quads()) return;
    for (EdgeHandle e : t.edges())
      if (scratch.edge_number_[e.index()] == unset)
        throw std::invalid_argument("canonical_form: edge " + std::to_string(e.index()) + " lies on no quad of a hex");
    for (QuadHandle q : t.quads())
      if (scratch.quad_number_[q.index()] == unset)
        throw std::invalid_argument("canonical_form: quad " + std::to_string(q.index()) + " lies on no hex");
    for (VertexHandle v : t.vertices())
      if (scratch.vertex_number_[v.index()] == unset)
        throw std::invalid_argument("canonical_form: vertex " + std::to_string(v.index()) + " lies on no hex");
  }

  // Walks on from order[head]; when the component is done, branches over every next start.
  void walk(std::size_t head) {
    while (head < order.size())
      if (!process(HexHandle(order[head++]))) return;
    if (order.size() == t.num_hexes()) {
      check_complete();
      if (less || best.empty()) {
        best = word;
        ++best_updates;
        less = false;
      }
      return;
    }
    for (HexHandle start : t.hexes()) {
      if (scratch.hex_frame_[start.index()] != unset) continue;
      for (std::uint32_t s = 0; s < 48; ++s) {
        const std::size_t trail_mark = scratch.trail_.size();
        const std::size_t word_mark = word.size();
        const std::size_t order_mark = order.size();
        const std::array<std::uint32_t, 3> counts{vertices, edges, quads};
        const bool less_mark = less;
        const std::size_t updates_mark = best_updates;
        set(hex_kind, start.index(), s);
        order.push_back(start.index());
        if (head > 0 || !best.empty()) ++scratch.starts_walked_;
        walk(order_mark);
        undo(trail_mark);
        word.resize(word_mark);
        order.resize(order_mark);
        vertices = counts[0];
        edges = counts[1];
        quads = counts[2];
        // If best changed below this point it shares the word so far; otherwise the old standing holds.
        less = best_updates == updates_mark ? less_mark : false;
      }
    }
  }

  void undo(std::size_t mark) {
    auto& trail = scratch.trail_;
    while (trail.size() > mark) {
      const std::uint32_t entry = trail.back();
      trail.pop_back();
      number(static_cast<Kind>(entry >> 30))[entry & 0x3FFFFFFFU] = unset;
    }
  }
};

CanonicalForm CanonicalFormer::operator()(const HexTopology& topology, std::span<const std::uint32_t> vertex_labels) {
  for (VertexHandle v : topology.vertices())
    if (v.index() < vertex_labels.size() && vertex_labels[v.index()] >= label_limit)
      throw std::invalid_argument("canonical_form: vertex " + std::to_string(v.index()) + " has label " +
                                  std::to_string(vertex_labels[v.index()]) + ", not below 2^20");
  vertex_number_.assign(topology.vertex_capacity(), unset);
  edge_number_.assign(topology.edge_capacity(), unset);
  quad_number_.assign(topology.quad_capacity(), unset);
  hex_frame_.assign(topology.hex_capacity(), unset);
  trail_.clear();
  starts_walked_ = 0;
  Walk walk{topology, vertex_labels, *this};
  walk.word = {static_cast<std::uint32_t>(topology.num_vertices()), static_cast<std::uint32_t>(topology.num_edges()),
               static_cast<std::uint32_t>(topology.num_quads()), static_cast<std::uint32_t>(topology.num_hexes())};
  walk.header = walk.word.size();
  if (topology.num_hexes() == 0) {
    if (topology.num_vertices() + topology.num_edges() + topology.num_quads() > 0) walk.check_complete();
    return {std::move(walk.word)};
  }
  walk.word.reserve(4 + 14 * topology.num_hexes() + 4 * topology.num_quads());
  // The header is the same for every start; best holds whole words, header included.
  walk.walk(0);
  return {std::move(walk.best)};
}

CanonicalForm canonical_form(const HexTopology& topology, std::span<const std::uint32_t> vertex_labels) {
  CanonicalFormer former;
  return former(topology, vertex_labels);
}

}  // namespace hexdual
