// HexDual::build: sheets by a union-find over edges (with the parity of each edge's direction, for
// orientability), chords by walking quads through opposite quads; every per-sheet count in one pass over
// each kind of entity, into flat arrays.
#include "hexdual/dual/hex_dual.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

#include "dual_extract.h"
#include "hexdual/topology/huge_pages.h"

namespace hexdual {

using dual_detail::invalid_index;

namespace {

/// Union-find over edges; the parity of x's direction relative to its parent's, the conflict flag and
/// the rank share one word per edge, so that both arrays can be handed on as scratch afterwards.
class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::uint32_t size) {
    reserve_with_huge_pages(meta_, size);
    meta_.assign(size, 0);
    reserve_with_huge_pages(parent_, size);
    for (std::uint32_t i = 0; i < size; ++i) parent_.push_back(i);
  }

  /// The root of x; compresses the path and leaves parity(x) relative to the root.
  std::uint32_t find(std::uint32_t x) {
    std::uint32_t root = x;
    std::uint32_t total = 0;
    while (parent_[root] != root) {
      total ^= meta_[root] & kParity;
      root = parent_[root];
    }
    while (parent_[x] != root && x != root) {
      const std::uint32_t next = parent_[x];
      const std::uint32_t step = meta_[x] & kParity;
      parent_[x] = root;
      meta_[x] = (meta_[x] & ~kParity) | total;
      total ^= step;
      x = next;
    }
    return root;
  }

  /// Records that the directions of a and b differ by `parity`.
  void unite(std::uint32_t a, std::uint32_t b, std::uint8_t parity) {
    std::uint32_t ra = find(a);
    std::uint32_t rb = find(b);
    const std::uint32_t relative = (parity ^ parity_of(a) ^ parity_of(b)) & kParity;
    if (ra == rb) {
      if (relative != 0) meta_[ra] |= kConflict;
      return;
    }
    if (rank(ra) < rank(rb)) std::swap(ra, rb);
    parent_[rb] = ra;
    meta_[rb] = (meta_[rb] & ~kParity) | relative;
    meta_[ra] |= meta_[rb] & kConflict;
    if (rank(ra) == rank(rb)) meta_[ra] += kRankOne;
  }

  [[nodiscard]] bool singleton(std::uint32_t x) const { return parent_[x] == x && rank(x) == 0; }
  [[nodiscard]] bool conflict(std::uint32_t root) const { return (meta_[root] & kConflict) != 0; }
  /// Hands on the arrays (paged in, contents unspecified) for reuse.
  std::vector<std::uint32_t> release_parent() { return std::move(parent_); }

 private:
  static constexpr std::uint32_t kParity = 1;
  static constexpr std::uint32_t kConflict = 2;
  static constexpr std::uint32_t kRankOne = 4;

  [[nodiscard]] std::uint32_t rank(std::uint32_t x) const { return meta_[x] >> 2; }
  // Parity of x relative to its root, valid right after find(x) (x is then a root or a root's child).
  [[nodiscard]] std::uint32_t parity_of(std::uint32_t x) const { return parent_[x] == x ? 0 : meta_[x] & kParity; }

  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> meta_;
};

struct SheetCounts {
  long long vertices = 0;
  long long edges = 0;
  long long boundary_edges = 0;
};

class Builder {
 public:
  Builder(const HexTopology& topology, std::pmr::memory_resource* lists) : t_(topology), lists_(lists) {}

  void build(std::vector<Sheet>& sheets, std::vector<Chord>& chords, dual_detail::ClassLabels& sheet_labels,
             dual_detail::ClassLabels& chord_labels, std::vector<std::uint32_t>& chord_min_quad) {
    scratch_ = find_sheets(sheets, sheet_labels);
    count_quads(sheets);
    count_boundary(sheets, scratch_);
    count_hexes(sheets);
    find_self_touching(sheets);
    for (std::size_t s = 0; s < sheets.size(); ++s) {
      const SheetCounts& c = counts_[s];
      sheets[s].meets_boundary = c.boundary_edges > 0;
      sheets[s].euler_characteristic =
          c.vertices - c.edges - c.boundary_edges + static_cast<long long>(sheets[s].edges.size());
    }
    find_chords(chords, chord_labels, chord_min_quad);
  }

 private:
  // The sheet of a live edge on some quad (a built dual's keys are its ids).
  [[nodiscard]] std::uint32_t sheet_index(EdgeHandle e) const { return (*edge_sheet_)[e.index()]; }

  // Sheets by union-find; ids by smallest edge. Returns an edge-sized scratch array for reuse.
  std::vector<std::uint32_t> find_sheets(std::vector<Sheet>& sheets, dual_detail::ClassLabels& labels) {
    const std::uint32_t num_edges = t_.edge_capacity();
    ParityUnionFind links(num_edges);
    for (QuadHandle q : t_.quads()) {
      const auto sides = t_.quad_edges(q);
      const std::array<VertexHandle, 4> v{t_.quad_vertex(q, 0), t_.quad_vertex(q, 1), t_.quad_vertex(q, 2),
                                          t_.quad_vertex(q, 3)};
      links.unite(sides[0].index(), sides[2].index(), dual_detail::pair_parity(v, 0));
      links.unite(sides[1].index(), sides[3].index(), dual_detail::pair_parity(v, 1));
    }
    std::vector<std::uint32_t>& edge_sheet = labels.key_of;
    reserve_with_huge_pages(edge_sheet, num_edges);
    edge_sheet.assign(num_edges, invalid_index);
    edge_sheet_ = &edge_sheet;
    // Sheets are numbered in the order of their first edge, which is their smallest; sheet_of_root holds
    // each union-find root's sheet (an edge-sized scratch array the chords reuse).
    std::vector<std::uint32_t> sheet_of_root;
    reserve_with_huge_pages(sheet_of_root, std::max(num_edges, t_.quad_capacity()));  // reused for the chords
    sheet_of_root.assign(num_edges, invalid_index);
    std::vector<std::uint32_t> sizes;
    for (EdgeHandle e : t_.edges()) {
      if (links.singleton(e.index())) continue;
      const std::uint32_t root = links.find(e.index());
      if (sheet_of_root[root] == invalid_index) {
        const auto id = static_cast<std::uint32_t>(sheets.size());
        sheet_of_root[root] = id;
        Sheet& sheet = sheets.emplace_back(lists_);
        sheet.id = SheetId(id);
        sheet.orientable = !links.conflict(root);
        sizes.push_back(0);
      }
      const std::uint32_t s = sheet_of_root[root];
      edge_sheet[e.index()] = s;
      ++sizes[s];
    }
    labels.parent.resize(sheets.size());
    for (std::uint32_t s = 0; s < sheets.size(); ++s) labels.parent[s] = s;
    labels.id_of = labels.parent;
    counts_.assign(sheets.size(), {});
    for (std::size_t s = 0; s < sheets.size(); ++s) sheets[s].edges.reserve(sizes[s]);
    for (EdgeHandle e : t_.edges()) {
      const std::uint32_t s = edge_sheet[e.index()];
      if (s != invalid_index) sheets[s].edges.push_back(e);
    }
    scratch2_ = std::move(sheet_of_root);
    return links.release_parent();
  }

  // Quad crossings (sheet edges), and the sheets' quad lists.
  void count_quads(std::vector<Sheet>& sheets) {
    std::vector<std::uint32_t> quads_per_sheet(sheets.size(), 0);
    for (QuadHandle q : t_.quads()) {
      const auto sides = t_.quad_edges(q);
      const std::uint32_t a = sheet_index(sides[0]);
      const std::uint32_t b = sheet_index(sides[1]);
      ++quads_per_sheet[a];
      if (b != a) ++quads_per_sheet[b];
    }
    // A sheet crosses about half as many hexes as quads (exactly so in a grid's interior).
    for (std::size_t s = 0; s < sheets.size(); ++s) {
      sheets[s].quads.reserve(quads_per_sheet[s]);
      sheets[s].hexes.reserve(quads_per_sheet[s] / 2 + 1);
    }
    for (QuadHandle q : t_.quads()) {
      const auto sides = t_.quad_edges(q);
      const std::uint32_t a = sheet_index(sides[0]);
      const std::uint32_t b = sheet_index(sides[1]);
      counts_[a].edges += 1;
      counts_[b].edges += 1;
      sheets[a].quads.push_back(q);
      if (b != a) sheets[b].quads.push_back(q);
    }
  }

  // Boundary quads (sheet vertices), boundary edges (sheet edges) and the boundary loops: components of
  // the (boundary quad, pair) nodes linked through boundary edges. `first_node` is edge-sized scratch.
  void count_boundary(std::vector<Sheet>& sheets, std::vector<std::uint32_t>& first_node) {
    std::fill(first_node.begin(), first_node.end(), invalid_index);
    std::vector<std::uint32_t> parent;
    std::vector<std::uint32_t> node_sheet;
    const auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (QuadHandle q : t_.quads()) {
      if (!t_.is_boundary(q)) continue;
      const auto sides = t_.quad_edges(q);
      const auto base = static_cast<std::uint32_t>(parent.size());
      for (int p = 0; p < 2; ++p) {
        parent.push_back(base + static_cast<std::uint32_t>(p));
        node_sheet.push_back(sheet_index(sides[p]));
        counts_[node_sheet.back()].vertices += 1;
      }
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t node = base + static_cast<std::uint32_t>(i % 2);
        std::uint32_t& first = first_node[sides[i].index()];
        if (first == invalid_index) {
          first = node;
          counts_[sheet_index(sides[i])].boundary_edges += 1;
          continue;
        }
        const std::uint32_t ra = find(first);
        const std::uint32_t rb = find(node);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
    for (std::uint32_t x = 0; x < parent.size(); ++x)
      if (parent[x] == x) ++sheets[node_sheet[x]].boundary_loops;
  }

  // Hex crossings (sheet vertices), self-intersection and the sheets' hex lists.
  void count_hexes(std::vector<Sheet>& sheets) {
    for (HexHandle h : t_.hexes()) {
      const auto directions = dual_detail::hex_direction_edges(t_, h);
      std::array<std::uint32_t, 3> s{};
      for (int d = 0; d < 3; ++d) {
        s[d] = sheet_index(directions[d]);
        counts_[s[d]].vertices += 1;
      }
      const bool ab = s[0] == s[1];
      const bool ac = s[0] == s[2];
      const bool bc = s[1] == s[2];
      sheets[s[0]].hexes.push_back(h);
      if (!ab) sheets[s[1]].hexes.push_back(h);
      if (!ac && !bc) sheets[s[2]].hexes.push_back(h);
      if (ab) sheets[s[0]].self_intersecting = true;
      if (ac) sheets[s[0]].self_intersecting = true;
      if (bc) sheets[s[1]].self_intersecting = true;
    }
  }

  // Two edges of one sheet at one vertex: walk each sheet's edges, stamping their ends with the sheet.
  void find_self_touching(std::vector<Sheet>& sheets) {
    std::vector<std::uint32_t>& stamp = scratch_;  // already paged in
    stamp.assign(t_.vertex_capacity(), invalid_index);
    for (std::uint32_t s = 0; s < sheets.size(); ++s)
      for (EdgeHandle e : sheets[s].edges)
        for (VertexHandle v : t_.edge_vertices(e)) {
          if (stamp[v.index()] == s) sheets[s].self_touching = true;
          stamp[v.index()] = s;
        }
  }

  // Chords: open ones from their smaller boundary quad, then closed ones from their smallest quad. A chord's
  // key is the order in which it was found; its id, the rank of its smallest quad.
  void find_chords(std::vector<Chord>& chords, dual_detail::ClassLabels& labels,
                   std::vector<std::uint32_t>& chord_min_quad) {
    const std::uint32_t num_quads = t_.quad_capacity();
    std::vector<std::uint32_t>& quad_found = labels.key_of;
    quad_found = std::move(scratch2_);  // already paged in
    quad_found.assign(num_quads, invalid_index);
    std::vector<std::uint32_t>& hex_stamp = scratch_;
    hex_stamp.assign(t_.hex_capacity(), invalid_index);
    std::vector<Chord> found;
    std::vector<std::uint32_t> min_quad;
    Chord scratch;
    const auto walk = [&](QuadHandle q) {
      const auto index = static_cast<std::uint32_t>(found.size());
      scratch.quads.clear();
      scratch.hexes.clear();
      scratch.closed = false;
      dual_detail::walk_chord(t_, q, t_.quad_hexes(q)[0], scratch, num_quads);
      Chord& chord = found.emplace_back(lists_);
      chord.quads.assign(scratch.quads.begin(), scratch.quads.end());
      chord.hexes.assign(scratch.hexes.begin(), scratch.hexes.end());
      chord.closed = scratch.closed;
      std::uint32_t smallest = q.index();
      for (QuadHandle x : chord.quads) {
        quad_found[x.index()] = index;
        smallest = std::min(smallest, x.index());
      }
      for (HexHandle h : chord.hexes) {
        if (hex_stamp[h.index()] == index) chord.self_intersecting = true;
        hex_stamp[h.index()] = index;
      }
      const auto sides = t_.quad_edges(q);
      chord.sheets = {SheetId(sheet_index(sides[0])), SheetId(sheet_index(sides[1]))};
      if (chord.sheets[1] < chord.sheets[0]) std::swap(chord.sheets[0], chord.sheets[1]);
      min_quad.push_back(smallest);
    };
    for (QuadHandle q : t_.quads())
      if (t_.num_quad_hexes(q) == 1 && quad_found[q.index()] == invalid_index) walk(q);
    for (QuadHandle q : t_.quads())
      if (t_.num_quad_hexes(q) == 2 && quad_found[q.index()] == invalid_index) walk(q);

    // Ids by smallest quad: sort the keys by it.
    std::vector<std::uint32_t> order(found.size());
    for (std::uint32_t f = 0; f < order.size(); ++f) order[f] = f;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return min_quad[a] < min_quad[b]; });
    labels.parent = order;  // overwritten below; reuses the allocation
    labels.id_of.assign(found.size(), invalid_index);
    chords.reserve(found.size());
    chord_min_quad.reserve(found.size());
    for (std::uint32_t f : order) {
      labels.id_of[f] = static_cast<std::uint32_t>(chords.size());
      Chord& chord = chords.emplace_back(std::move(found[f]));
      chord.id = ChordId(static_cast<std::uint32_t>(chords.size() - 1));
      chord_min_quad.push_back(min_quad[f]);
    }
    for (std::uint32_t f = 0; f < order.size(); ++f) labels.parent[f] = f;
  }

  const HexTopology& t_;
  std::pmr::memory_resource* lists_;  // where the sheets' and chords' lists go
  const std::vector<std::uint32_t>* edge_sheet_ = nullptr;  // the output array, for sheet_index
  std::vector<SheetCounts> counts_;
  std::vector<std::uint32_t> scratch_;   // edge-sized scratch, reused across passes
  std::vector<std::uint32_t> scratch2_;  // another, for the chord labels
};

template <class V, class A>
std::size_t bytes(const std::vector<V, A>& v) {
  return v.capacity() * sizeof(V);
}

// The bytes of every list of a built dual, nearly: each edge is in one sheet, each quad in one chord and
// crossed by one or two sheets, each hex crossed by up to three sheets and in up to three chords.
std::size_t expected_list_bytes(const HexTopology& t) {
  const std::size_t handles = t.num_edges() + 3 * t.num_quads() + 6 * t.num_hexes();
  return handles * sizeof(std::uint32_t) + (std::size_t{1} << 20);
}

}  // namespace

HexDual::~HexDual() {
  sheets_.clear();  // before the arena their lists live in
  chords_.clear();
}

HexDual& HexDual::operator=(const HexDual& other) {
  if (this != &other) *this = HexDual(other);  // never copy-assign lists into this dual's arena
  return *this;
}

HexDual HexDual::build(const HexTopology& topology) {
  HexDual dual;
  dual.lists_arena_ = std::make_shared<HugePageArena>(expected_list_bytes(topology));
  Builder(topology, dual.lists_arena_.get()).build(dual.sheets_, dual.chords_, dual.sheet_labels_, dual.chord_labels_, dual.chord_min_quad_);
  dual.live_sheets_ = dual.sheets_.size();
  dual.live_chords_ = dual.chords_.size();
  return dual;
}

void HexDual::require_fresh() const {
  if (!is_fresh())
    throw std::logic_error("HexDual: changed by update_dual and not refreshed; call refresh(topology) first");
}

const std::vector<Sheet>& HexDual::sheets() const {
  require_fresh();
  return sheets_;
}

const std::vector<Chord>& HexDual::chords() const {
  require_fresh();
  return chords_;
}

const Sheet& HexDual::sheet(SheetId s) const {
  require_fresh();
  if (s.index() >= sheets_.size())
    throw std::out_of_range("HexDual::sheet: sheet " + std::to_string(s.index()) + " does not exist (the dual has " +
                            std::to_string(sheets_.size()) + ")");
  return sheets_.at(s.index());
}

const Chord& HexDual::chord(ChordId c) const {
  require_fresh();
  if (c.index() >= chords_.size())
    throw std::out_of_range("HexDual::chord: chord " + std::to_string(c.index()) + " does not exist (the dual has " +
                            std::to_string(chords_.size()) + ")");
  return chords_.at(c.index());
}

std::vector<SheetCrossing> HexDual::crossings() const {
  require_fresh();
  std::vector<std::tuple<SheetId, SheetId, ChordId>> pairs;
  pairs.reserve(chords_.size());
  for (const Chord& c : chords_) pairs.emplace_back(c.sheets[0], c.sheets[1], c.id);
  std::sort(pairs.begin(), pairs.end());
  std::vector<SheetCrossing> result;
  for (const auto& [a, b, c] : pairs) {
    if (result.empty() || result.back().first != a || result.back().second != b) result.push_back({a, b, {}});
    result.back().chords.push_back(c);
  }
  return result;
}

std::size_t HexDual::memory_bytes() const {
  std::size_t total = bytes(sheets_) + bytes(chords_) + sheet_labels_.memory_bytes() + chord_labels_.memory_bytes() +
                      bytes(chord_min_quad_) + bytes(stale_sheets_) + bytes(stale_sheet_seed_) +
                      bytes(free_sheet_ids_) + bytes(stale_chords_) + bytes(stale_chord_seed_) +
                      bytes(free_chord_ids_);
  for (const Sheet& s : sheets_) total += bytes(s.edges) + bytes(s.hexes) + bytes(s.quads);
  for (const Chord& c : chords_) total += bytes(c.quads) + bytes(c.hexes);
  return total;
}

bool operator==(const HexDual& a, const HexDual& b) {
  a.require_fresh();
  b.require_fresh();
  if (a.sheets_ != b.sheets_ || a.chords_ != b.chords_) return false;
  const std::size_t edges = std::max(a.sheet_labels_.key_of.size(), b.sheet_labels_.key_of.size());
  for (std::size_t e = 0; e < edges; ++e)
    if (a.sheet_of(EdgeHandle(static_cast<std::uint32_t>(e))) != b.sheet_of(EdgeHandle(static_cast<std::uint32_t>(e))))
      return false;
  const std::size_t quads = std::max(a.chord_labels_.key_of.size(), b.chord_labels_.key_of.size());
  for (std::size_t q = 0; q < quads; ++q)
    if (a.chord_of(QuadHandle(static_cast<std::uint32_t>(q))) != b.chord_of(QuadHandle(static_cast<std::uint32_t>(q))))
      return false;
  return true;
}

namespace {

[[noreturn]] void not_of_this_mesh(const char* what, const std::string& entity) {
  throw std::invalid_argument(std::string(what) + ": the dual names " + entity +
                              ", which the mesh does not have: build (or update) the dual after editing the mesh");
}

}  // namespace

void require_sheet_of(const HexTopology& topology, const HexDual& dual, SheetId sheet, const char* what) {
  for (EdgeHandle e : dual.sheet(sheet).edges)
    if (!topology.is_alive(e)) not_of_this_mesh(what, "edge " + std::to_string(e.index()));
  for (QuadHandle q : dual.sheet(sheet).quads)
    if (!topology.is_alive(q)) not_of_this_mesh(what, "quad " + std::to_string(q.index()));
  for (HexHandle h : dual.sheet(sheet).hexes)
    if (!topology.is_alive(h)) not_of_this_mesh(what, "hex " + std::to_string(h.index()));
}

void require_dual_of(const HexTopology& topology, const HexDual& dual, const char* what) {
  std::size_t edges = 0, quads = 0;
  for (const Sheet& sheet : dual.sheets()) {
    require_sheet_of(topology, dual, sheet.id, what);
    edges += sheet.edges.size();
  }
  for (const Chord& chord : dual.chords()) {
    for (QuadHandle q : chord.quads)
      if (!topology.is_alive(q)) not_of_this_mesh(what, "quad " + std::to_string(q.index()));
    for (HexHandle h : chord.hexes)
      if (!topology.is_alive(h)) not_of_this_mesh(what, "hex " + std::to_string(h.index()));
    quads += chord.quads.size();
  }
  // Every live edge on a quad is in one sheet, every live quad on a hex in one chord.
  std::size_t mesh_edges = 0, mesh_quads = 0;
  for (EdgeHandle e : topology.edges()) mesh_edges += topology.quads_at_edge(e).empty() ? 0 : 1;
  for (QuadHandle q : topology.quads()) mesh_quads += topology.quad_hexes(q)[0].is_valid() || topology.quad_hexes(q)[1].is_valid() ? 1 : 0;
  if (edges != mesh_edges || quads != mesh_quads)
    throw std::invalid_argument(std::string(what) + ": the dual's sheets hold " + std::to_string(edges) + " edges and its chords " +
                                std::to_string(quads) + " quads, the mesh has " + std::to_string(mesh_edges) + " and " +
                                std::to_string(mesh_quads) + ": build (or update) the dual after editing the mesh");
}

}  // namespace hexdual
