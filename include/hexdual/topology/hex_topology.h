// HexTopology: the explicit topology kernel of a hexahedral mesh.
//
// Vertices, edges, quads and hexes are explicit entities with explicit incidences; nothing here looks an
// entity up by its vertices. That lets the kernel hold states that are not cell complexes, exactly as the
// dual operations leave them: two quads on the same 4 vertices and 4 edges, two hexes on the same 8
// vertices sharing 5 quads (an atomic pillow), two edges on the same 2 vertices (an open-collapse).
//
// Downward incidences are stored: an edge its 2 vertices, a quad its 4 edges in cyclic order and the
// direction each is traversed in, which gives its 4 vertices in cyclic order (edge i joins vertex i and
// vertex i+1; storing the vertices again would cost a fifth of the kernel's memory), a hex its 8 vertices in VTK order and its 6 quads by
// local face number (see hex_reference_element.h). Upward incidences are stored as intrusive lists
// threaded through the downward slots (vertex -> edges, edge -> quads) and as the 1 or 2 hexes of a quad;
// the cyclic order of quads around an edge is recovered by walking through the hexes.
//
// Creation is O(1) amortised, deletion O(valence). Deleted entities are tombstones: handles stay valid
// until compact(), which renumbers densely and returns the maps from old to new handles. The kernel knows
// nothing of coordinates or files (see mesh/hex_mesh.h for a mesh with geometry).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual {

/// Thrown when a topology edit's precondition fails; the topology is unchanged when it is thrown.
class TopologyError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// The quads around an edge in cyclic order: quads[i] and quads[i+1] are faces of hexes[i].
/// For a fan (an edge on the boundary) the first and last quads have a single hex there; for a
/// cycle (an interior edge) hexes.size() == quads.size() and hexes.back() joins the last quad to the first.
struct EdgeStar {
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;
  bool closed = false;    ///< true for a cycle, false for a fan
  bool complete = true;   ///< false when the edge has quads the walk did not reach (a non-manifold edge)
};

/// Maps from the handles before compact() to those after; invalid for entities that were deleted.
struct CompactionMap {
  std::vector<VertexHandle> vertices;
  std::vector<EdgeHandle> edges;
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;
};

/// A forward range over the live handles of one kind of entity.
template <class H, class Kernel>
class HandleRange {
 public:
  class iterator {
   public:
    using value_type = H;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    iterator(const Kernel* kernel, std::uint32_t index, std::uint32_t end)
        : kernel_(kernel), index_(index), end_(end) {
      skip_dead();
    }
    H operator*() const { return H(index_); }
    iterator& operator++() {
      ++index_;
      skip_dead();
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const iterator& other) const { return index_ == other.index_; }

   private:
    void skip_dead() {
      while (index_ < end_ && !kernel_->is_alive(H(index_))) ++index_;
    }
    const Kernel* kernel_ = nullptr;
    std::uint32_t index_ = 0;
    std::uint32_t end_ = 0;
  };

  HandleRange(const Kernel* kernel, std::uint32_t end) : kernel_(kernel), end_(end) {}
  [[nodiscard]] iterator begin() const { return iterator(kernel_, 0, end_); }
  [[nodiscard]] iterator end() const { return iterator(kernel_, end_, end_); }

 private:
  const Kernel* kernel_;
  std::uint32_t end_;
};

/// The entities threaded on one of the kernel's upward lists (the quads at an edge, the edges at a vertex),
/// read straight from the list without allocating: a forward range of H, valid until the topology changes.
/// A list links slots, one per downward incidence: slot s is side s % SlotsPerEntity of entity s / SlotsPerEntity.
template <class H, std::uint32_t SlotsPerEntity>
class SlotChain {
 public:
  static constexpr std::uint32_t end_slot = 0xffffffffU;

  class iterator {
   public:
    using value_type = H;
    using difference_type = std::ptrdiff_t;
    using reference = H;
    using pointer = void;
    using iterator_category = std::input_iterator_tag;  // yields values, not references
    using iterator_concept = std::forward_iterator_tag;

    iterator() = default;
    iterator(const std::uint32_t* next_slot, std::uint32_t slot) : next_slot_(next_slot), slot_(slot) {}
    H operator*() const { return H(slot_ / SlotsPerEntity); }
    /// Which of the entity's sides (an edge's end, a quad's side) links it into the list.
    [[nodiscard]] std::uint32_t side() const { return slot_ % SlotsPerEntity; }
    iterator& operator++() {
      slot_ = next_slot_[slot_];
      return *this;
    }
    iterator operator++(int) {
      iterator before = *this;
      ++*this;
      return before;
    }
    friend bool operator==(const iterator& a, const iterator& b) { return a.slot_ == b.slot_; }

   private:
    const std::uint32_t* next_slot_ = nullptr;
    std::uint32_t slot_ = end_slot;
  };

  SlotChain(const std::uint32_t* next_slot, std::uint32_t first_slot) : next_slot_(next_slot), first_(first_slot) {}
  [[nodiscard]] iterator begin() const { return {next_slot_, first_}; }
  [[nodiscard]] iterator end() const { return {next_slot_, end_slot}; }
  [[nodiscard]] bool empty() const { return first_ == end_slot; }
  /// Counts them (a walk along the list).
  [[nodiscard]] std::size_t size() const {
    std::size_t n = 0;
    for (auto it = begin(); it != end(); ++it) ++n;
    return n;
  }
  [[nodiscard]] std::vector<H> to_vector() const { return {begin(), end()}; }

 private:
  const std::uint32_t* next_slot_;
  std::uint32_t first_;
};

/// The quads that have an edge as a side (HexTopology::quads_at_edge).
using QuadsAtEdge = SlotChain<QuadHandle, 4>;
/// The edges that have a vertex as an end (HexTopology::edges_at_vertex).
using EdgesAtVertex = SlotChain<EdgeHandle, 2>;

class HexTopology {
 public:
  // ---- sizes ------------------------------------------------------------------------------------------
  [[nodiscard]] std::size_t num_vertices() const { return live_vertices_; }
  [[nodiscard]] std::size_t num_edges() const { return live_edges_; }
  [[nodiscard]] std::size_t num_quads() const { return live_quads_; }
  [[nodiscard]] std::size_t num_hexes() const { return live_hexes_; }
  /// One past the largest handle index ever created (live or deleted) since the last compaction.
  [[nodiscard]] std::uint32_t vertex_capacity() const { return static_cast<std::uint32_t>(vertex_alive_.size()); }
  [[nodiscard]] std::uint32_t edge_capacity() const { return static_cast<std::uint32_t>(edge_first_quad_slot_.size()); }
  [[nodiscard]] std::uint32_t quad_capacity() const { return static_cast<std::uint32_t>(quad_hexes_.size() / 2); }
  [[nodiscard]] std::uint32_t hex_capacity() const { return static_cast<std::uint32_t>(hex_quads_.size() / 6); }

  /// The four capacities at once, e.g. before a run that may be rolled back.
  struct Capacities {
    std::uint32_t vertices = 0, edges = 0, quads = 0, hexes = 0;
    friend bool operator==(const Capacities&, const Capacities&) = default;
  };
  [[nodiscard]] Capacities capacities() const {
    return {vertex_capacity(), edge_capacity(), quad_capacity(), hex_capacity()};
  }
  /// Gives back the slots of deleted entities at the end of each kind's slots, but none below `floor`, so
  /// that a rolled-back run leaves the next handles what they were before it. No live entity refers to a
  /// deleted one, so no live handle changes; but an edit log (a journal's undone steps) that may revive a
  /// slot must lie below `floor`: give the capacities from before the edits being rolled back, as
  /// all_or_nothing does. Allocates nothing.
  void release_deleted_tail(const Capacities& floor);

  /// Reserve storage for the given numbers of entities (an optimisation for builders).
  void reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes);

  // ---- liveness and iteration -------------------------------------------------------------------------
  [[nodiscard]] bool is_alive(VertexHandle v) const { return v.index() < vertex_capacity() && vertex_alive_[v.index()]; }
  [[nodiscard]] bool is_alive(EdgeHandle e) const { return e.index() < edge_capacity() && edge_vertices_[2 * std::size_t{e.index()}].is_valid(); }
  [[nodiscard]] bool is_alive(QuadHandle q) const { return q.index() < quad_capacity() && quad_edges_[4 * std::size_t{q.index()}].is_valid(); }
  [[nodiscard]] bool is_alive(HexHandle h) const { return h.index() < hex_capacity() && hex_vertices_[8 * std::size_t{h.index()}].is_valid(); }

  [[nodiscard]] HandleRange<VertexHandle, HexTopology> vertices() const { return {this, vertex_capacity()}; }
  [[nodiscard]] HandleRange<EdgeHandle, HexTopology> edges() const { return {this, edge_capacity()}; }
  [[nodiscard]] HandleRange<QuadHandle, HexTopology> quads() const { return {this, quad_capacity()}; }
  [[nodiscard]] HandleRange<HexHandle, HexTopology> hexes() const { return {this, hex_capacity()}; }

  // ---- creation (O(1) amortised); each checks its preconditions and throws TopologyError first ---------
  VertexHandle add_vertex();
  /// A new edge between two distinct live vertices. Another edge on the same two vertices may exist.
  EdgeHandle add_edge(VertexHandle a, VertexHandle b);
  /// A new quad; edges[i] must join vertices[i] and vertices[(i+1)%4]. The 4 vertices must be distinct.
  QuadHandle add_quad(const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges);
  /// A new hex with corners in VTK order and quads[f] on local face f: each quad's vertex cycle must be
  /// face f's corners up to rotation and reversal, and each quad must have fewer than 2 hexes.
  HexHandle add_hex(const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads);
  /// The same three without checking their preconditions, for a builder that guarantees them by
  /// construction (build_hex_mesh: distinct corners, quads made from the hexes' own faces, at most two
  /// hexes per quad); checking them costs a third of building a million hexes. A violated precondition
  /// leaves the kernel inconsistent: everything else uses the checked ones.
  EdgeHandle add_edge_unchecked(VertexHandle a, VertexHandle b);
  QuadHandle add_quad_unchecked(const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges);
  HexHandle add_hex_unchecked(const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads);

  /// Bring a deleted entity back under its old handle, with the same preconditions as add_*; the handle
  /// must be a tombstone (deleted and not compacted away). Undo uses these to restore exact handles.
  void revive_vertex(VertexHandle v);
  void revive_edge(EdgeHandle e, VertexHandle a, VertexHandle b);
  void revive_quad(QuadHandle q, const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges);
  void revive_hex(HexHandle h, const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads);

  /// Puts quad q on local face f of hex h in place of the quad there (which keeps its other hex, if any).
  /// q must have face f's vertex cycle and fewer than 2 hexes. O(1); h keeps its handle.
  void replace_hex_quad(HexHandle h, int face, QuadHandle q);

  // ---- deletion (O(valence)); an entity can only be deleted once nothing above it uses it -------------
  void delete_hex(HexHandle h);
  void delete_quad(QuadHandle q);  ///< requires that no hex uses q
  void delete_edge(EdgeHandle e);  ///< requires that no quad uses e
  void delete_vertex(VertexHandle v);  ///< requires that no edge uses v

  /// Renumber the live entities densely, in their current order. All handles change.
  CompactionMap compact();

  // ---- downward incidences ----------------------------------------------------------------------------
  // The accessors below (and the upward ones and queries) take live handles and do not check them, as
  // they sit in every loop: a dead, invalid or foreign handle reads past the arrays. Check is_alive() for
  // a handle from outside (find_edge returns an invalid one when there is no edge).
  [[nodiscard]] std::array<VertexHandle, 2> edge_vertices(EdgeHandle e) const {
    return {edge_vertices_[2 * std::size_t{e.index()}], edge_vertices_[2 * std::size_t{e.index()} + 1]};
  }
  /// The quad's 4 vertices in cyclic order (held as its edges and the direction each is traversed in).
  [[nodiscard]] std::array<VertexHandle, 4> quad_vertices(QuadHandle q) const {
    return {quad_vertex(q, 0), quad_vertex(q, 1), quad_vertex(q, 2), quad_vertex(q, 3)};
  }
  /// Vertex i of quad q: the end of edge i that the cycle leaves from.
  [[nodiscard]] VertexHandle quad_vertex(QuadHandle q, int i) const {
    const std::size_t slot = 4 * std::size_t{q.index()} + static_cast<std::size_t>(i);
    return edge_vertices_[2 * std::size_t{quad_edges_[slot].index()} + ((quad_reversed_[q.index()] >> i) & 1U)];
  }
  [[nodiscard]] std::span<const EdgeHandle, 4> quad_edges(QuadHandle q) const {
    return std::span<const EdgeHandle, 4>(&quad_edges_[4 * std::size_t{q.index()}], 4);
  }
  [[nodiscard]] std::span<const VertexHandle, 8> hex_vertices(HexHandle h) const {
    return std::span<const VertexHandle, 8>(&hex_vertices_[8 * std::size_t{h.index()}], 8);
  }
  [[nodiscard]] std::span<const QuadHandle, 6> hex_quads(HexHandle h) const {
    return std::span<const QuadHandle, 6>(&hex_quads_[6 * std::size_t{h.index()}], 6);
  }

  // ---- upward incidences ------------------------------------------------------------------------------
  /// Every edge that has v as an end, in no particular order; a lazy range (.to_vector() for a list).
  [[nodiscard]] EdgesAtVertex edges_at_vertex(VertexHandle v) const {
    return {edge_next_slot_.data(), vertex_first_edge_slot_[v.index()]};
  }
  /// An edge joining a and b (the first on a's list), or an invalid handle when there is none.
  [[nodiscard]] EdgeHandle find_edge(VertexHandle a, VertexHandle b) const {
    const EdgesAtVertex at_a = edges_at_vertex(a);
    for (auto it = at_a.begin(); it != at_a.end(); ++it)
      if (edge_vertices_[2 * std::size_t{(*it).index()} + 1 - it.side()] == b) return *it;
    return {};
  }
  /// Every quad that has e as a side, in no particular order (use edge_star for the cyclic order); a lazy
  /// range (.to_vector() for a list).
  [[nodiscard]] QuadsAtEdge quads_at_edge(EdgeHandle e) const {
    return {quad_next_slot_.data(), edge_first_quad_slot_[e.index()]};
  }
  /// Every hex that has v as a corner, each once, sorted by handle.
  [[nodiscard]] std::vector<HexHandle> hexes_at_vertex(VertexHandle v) const;
  /// The 0, 1 or 2 hexes on quad q, sorted by handle; the second is invalid when q has fewer than 2.
  [[nodiscard]] std::array<HexHandle, 2> quad_hexes(QuadHandle q) const {
    return {quad_hexes_[2 * std::size_t{q.index()}], quad_hexes_[2 * std::size_t{q.index()} + 1]};
  }
  [[nodiscard]] int num_quad_hexes(QuadHandle q) const {
    return int{quad_hexes_[2 * std::size_t{q.index()}].is_valid()} + int{quad_hexes_[2 * std::size_t{q.index()} + 1].is_valid()};
  }
  [[nodiscard]] std::size_t edge_valence(EdgeHandle e) const;  ///< number of quads at e

  // ---- queries the dual needs -------------------------------------------------------------------------
  /// A quad on exactly one hex.
  [[nodiscard]] bool is_boundary(QuadHandle q) const { return num_quad_hexes(q) == 1; }
  /// The hex across q from h, or an invalid handle when q is on the boundary.
  [[nodiscard]] HexHandle other_hex(QuadHandle q, HexHandle h) const;
  /// The local face number of q in h, or -1.
  [[nodiscard]] int local_face(HexHandle h, QuadHandle q) const;
  /// The local index (0..3) of e among q's edges, or -1.
  [[nodiscard]] int local_edge(QuadHandle q, EdgeHandle e) const;
  /// The edge of q opposite e (the link that defines sheets).
  [[nodiscard]] EdgeHandle opposite_edge(QuadHandle q, EdgeHandle e) const;
  /// The quad of h opposite q (the link that defines chords).
  [[nodiscard]] QuadHandle opposite_quad(HexHandle h, QuadHandle q) const;
  /// The other quad of h that has e as a side (each edge of a hex lies on two of its faces).
  [[nodiscard]] QuadHandle other_quad_at_edge(HexHandle h, QuadHandle q, EdgeHandle e) const;
  /// The quads around e in cyclic order, walking from quad to quad through the hexes.
  [[nodiscard]] EdgeStar edge_star(EdgeHandle e) const;
  /// The same into `star`, reusing its lists' memory (for a pass over every edge).
  void edge_star(EdgeHandle e, EdgeStar& star) const;
  /// Every live quad on exactly one hex.
  [[nodiscard]] std::vector<QuadHandle> boundary_quads() const;

  /// Bytes held by the kernel's arrays (capacity, not size): for memory benchmarks.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  // A slot names one downward incidence: (edge, end k) as 2e+k, (quad, side i) as 4q+i.
  static constexpr std::uint32_t no_slot = Handle<VertexTag>::invalid_index;
  static_assert(no_slot == QuadsAtEdge::end_slot && no_slot == EdgesAtVertex::end_slot);

  void check_new_edge(VertexHandle a, VertexHandle b, const char* what) const;
  void check_new_quad(const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges,
                      const char* what) const;
  void check_new_hex(const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads,
                     const char* what) const;
  template <class H>
  void check_revivable(H h, const char* what) const;
  std::uint32_t capacity_of(VertexHandle) const;
  std::uint32_t capacity_of(EdgeHandle) const;
  std::uint32_t capacity_of(QuadHandle) const;
  std::uint32_t capacity_of(HexHandle) const;
  void fill_edge(EdgeHandle e, VertexHandle a, VertexHandle b);
  void fill_quad(QuadHandle q, const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges);
  void fill_hex(HexHandle h, const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads);
  void attach_hex_to_quad(QuadHandle q, HexHandle h);
  void link_edge_to_vertex(EdgeHandle e, int end);
  void unlink_edge_from_vertex(EdgeHandle e, int end);
  void link_quad_to_edge(QuadHandle q, int side);
  void unlink_quad_from_edge(QuadHandle q, int side);

  std::vector<std::uint8_t> vertex_alive_;
  std::vector<std::uint32_t> vertex_first_edge_slot_;  // head of vertex -> edges list
  std::vector<VertexHandle> edge_vertices_;            // 2 per edge; invalid first entry = deleted
  std::vector<std::uint32_t> edge_next_slot_;          // 2 per edge: next edge slot at the same vertex
  std::vector<std::uint32_t> edge_first_quad_slot_;    // head of edge -> quads list
  std::vector<EdgeHandle> quad_edges_;                 // 4 per quad; invalid first entry = deleted
  std::vector<std::uint8_t> quad_reversed_;            // bit i: edge i runs from vertex i+1 to vertex i
  std::vector<std::uint32_t> quad_next_slot_;          // 4 per quad: next quad slot at the same edge
  std::vector<HexHandle> quad_hexes_;                  // 2 per quad, filled from the front
  std::vector<VertexHandle> hex_vertices_;             // 8 per hex; invalid first entry = deleted
  std::vector<QuadHandle> hex_quads_;                  // 6 per hex

  std::size_t live_vertices_ = 0;
  std::size_t live_edges_ = 0;
  std::size_t live_quads_ = 0;
  std::size_t live_hexes_ = 0;
};

/// True when the quad's vertex cycle equals `cycle` up to rotation and reversal.
[[nodiscard]] bool same_cycle(std::span<const VertexHandle, 4> quad, const std::array<VertexHandle, 4>& cycle);

/// The corners of local face f of hex h, in the reference element's order.
[[nodiscard]] std::array<VertexHandle, 4> hex_face_vertices(const HexTopology& topology, HexHandle h, int face);

/// False when the two hexes of interior quad q both run through q's vertex cycle the same way with their
/// outward normals (one of them lists its corners inside out relative to the other, so no placement makes
/// both positive without them overlapping); true otherwise (a boundary quad, or corners not q's).
[[nodiscard]] bool hexes_oriented_alike(const HexTopology& topology, QuadHandle q);

}  // namespace hexdual
