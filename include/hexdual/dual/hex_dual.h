// HexDual: the sheets and chords of a hex mesh (its dual surfaces and dual curves), and how they meet.
//
// A sheet is a class of edges linked by "opposite edge in a quad"; a chord is a class of quads linked by
// "opposite quad in a hex" (paper, section 2.1). Both are found in time linear in the mesh. HexDual::build
// numbers them canonically: sheets by their smallest edge handle, chords by their smallest quad handle, so
// the same mesh always gives the same ids. Every list in a Sheet or Chord is a function of the topology
// alone (see the order rules below), so two duals of the same topology compare equal (operator==).
//
// Kept up to date (dual/dual_update.h): update_dual brings sheet_of, chord_of and the set of sheets and
// chords up to date in time proportional to the edit; ids of untouched sheets and chords do not change
// (new ones get the ids of vanished ones, or new ids). The sheets and chords
// it touched become stale: their lists and facts are recomputed by refresh(topology), which also renumbers
// everything canonically, so that a refreshed dual equals HexDual::build of the same topology, ids and all.
// Reading a sheet or chord of a dual that is not fresh throws std::logic_error (is_fresh() says).
//
// A sheet seen as a surface (its sheet diagram): a vertex per (hex, direction) it crosses and per (boundary
// quad, pair of opposite edges) it meets, an edge per (quad, pair of opposite edges) it crosses and per
// boundary edge it contains, a 2-cell per edge. Its Euler characteristic, boundary loops and orientability
// are those of that surface. A hex's 12 edges fall in 3 directions of 4 parallel edges; a quad's 4 edges in
// 2 pairs of opposite edges (sides 0,2 and sides 1,3). A boundary quad is a quad on exactly one hex; a
// boundary edge an edge on at least one boundary quad.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <memory_resource>
#include <vector>

#include "hexdual/topology/hex_topology.h"
#include "hexdual/topology/huge_page_arena.h"

namespace hexdual {

struct SheetTag {};
struct ChordTag {};
using SheetId = Handle<SheetTag>;
using ChordId = Handle<ChordTag>;

/// The lists of a sheet or chord. Those of a built dual live in one arena it owns (for speed on big meshes,
/// see topology/huge_page_arena.h); a copy of a Sheet or Chord, like a default-constructed one, holds its
/// lists on the heap, so it stays valid after the dual is gone.
template <class H>
using HandleList = std::pmr::vector<H>;

struct Chord {
  Chord() = default;
  /// Empty lists that allocate from `lists`.
  explicit Chord(std::pmr::memory_resource* lists) : quads(lists), hexes(lists) {}

  ChordId id;
  /// The quads in order along the chord; hexes[i] lies between quads[i] and quads[i+1] (and for a closed
  /// chord hexes.back() between quads.back() and quads.front()). An open chord starts at the smaller of its
  /// two boundary quads and ends on the other; a closed chord starts at its smallest quad and leaves it
  /// through that quad's first hex (HexTopology::quad_hexes(q)[0]).
  HandleList<QuadHandle> quads;
  HandleList<HexHandle> hexes;
  bool closed = false;             ///< a cycle, meeting no boundary
  bool self_intersecting = false;  ///< passes through some hex twice (through two pairs of its faces)
  /// The two sheets it lies on (the sheets of its quads' two pairs of opposite edges), sheets[0] <= sheets[1].
  /// Equal when a sheet crosses itself along this chord (then that sheet is self_intersecting).
  std::array<SheetId, 2> sheets;

  friend bool operator==(const Chord&, const Chord&) = default;
};

struct Sheet {
  Sheet() = default;
  /// Empty lists that allocate from `lists`.
  explicit Sheet(std::pmr::memory_resource* lists) : edges(lists), hexes(lists), quads(lists) {}

  SheetId id;
  HandleList<EdgeHandle> edges;   ///< sorted; edges.front() is the smallest, which gives the id order
  HandleList<HexHandle> hexes;    ///< each hex it crosses, once, sorted
  HandleList<QuadHandle> quads;   ///< each quad it crosses (has a pair of opposite edges in it), once, sorted
  bool meets_boundary = false;     ///< some of its edges are boundary edges
  /// Crosses some hex in two or three of its directions. Equivalently: some chord has both its sheets
  /// equal to this one (the sheet passes through itself along that chord).
  bool self_intersecting = false;
  /// Two distinct edges of the sheet share a vertex: the sheet meets the dual 3-cell of that vertex in
  /// more than one 2-cell. Every self-intersecting sheet is self-touching; a sheet that is self-touching
  /// but not self-intersecting touches itself at a point without crossing itself (also the case for two
  /// edges on the same two vertices, as an open-collapse leaves them).
  bool self_touching = false;
  int boundary_loops = 0;          ///< boundary curves of the sheet as a surface
  long long euler_characteristic = 0;  ///< V - E + F of the sheet as a surface
  /// Its edges can be given directions so that, in every quad it crosses, the two opposite edges in it are
  /// parallel (in quad (v0 v1 v2 v3), v0->v1 is parallel to v3->v2 and v1->v2 to v0->v3): the sheet is
  /// two-sided. False for a Moebius band or a Boy surface.
  bool orientable = true;
  /// Closed: meets no boundary (a sphere, a torus, a Boy surface...).
  [[nodiscard]] bool closed() const { return !meets_boundary; }

  friend bool operator==(const Sheet&, const Sheet&) = default;
};

/// Two sheets crossing along a chord.
struct SheetCrossing {
  SheetId first;   ///< first <= second (equal for a sheet crossing itself)
  SheetId second;
  std::vector<ChordId> chords;  ///< sorted

  friend bool operator==(const SheetCrossing&, const SheetCrossing&) = default;
};

namespace dual_detail {

/// Which class (sheet or chord) each entity of one kind belongs to, as entity -> key -> id. Keys are stable
/// handles of classes: merging two classes points one key at the other (O(1)), and renumbering the classes
/// rewrites one id per key instead of one per entity.
struct ClassLabels {
  static constexpr std::uint32_t none = 0xffffffffU;
  std::vector<std::uint32_t> key_of;  ///< by entity index: its key, or none
  std::vector<std::uint32_t> parent;  ///< by key: the key it was merged into, or itself
  std::vector<std::uint32_t> id_of;   ///< by key, meaningful at roots: the class id
  [[nodiscard]] std::uint32_t root(std::uint32_t key) const {
    while (parent[key] != key) key = parent[key];
    return key;
  }
  [[nodiscard]] std::uint32_t id(std::uint32_t entity) const {
    if (entity >= key_of.size() || key_of[entity] == none) return none;
    return id_of[root(key_of[entity])];
  }
  std::uint32_t new_key(std::uint32_t id) {
    const auto key = static_cast<std::uint32_t>(parent.size());
    parent.push_back(key);
    id_of.push_back(id);
    return key;
  }
  [[nodiscard]] std::size_t memory_bytes() const {
    return (key_of.capacity() + parent.capacity() + id_of.capacity()) * sizeof(std::uint32_t);
  }
};

}  // namespace dual_detail

class HexDual {
 public:
  HexDual() = default;
  ~HexDual();
  HexDual(HexDual&&) noexcept = default;
  HexDual& operator=(HexDual&&) noexcept = default;
  HexDual(const HexDual&) = default;  // the copy's lists are on the heap
  HexDual& operator=(const HexDual& other);

  /// Extracts every sheet and chord of the mesh; linear time, flat arrays.
  [[nodiscard]] static HexDual build(const HexTopology& topology);

  /// Every slot by id; requires is_fresh() (then there is no unused id).
  [[nodiscard]] const std::vector<Sheet>& sheets() const;
  [[nodiscard]] const std::vector<Chord>& chords() const;
  /// Requires is_fresh().
  [[nodiscard]] const Sheet& sheet(SheetId s) const;
  [[nodiscard]] const Chord& chord(ChordId c) const;
  /// The sheet an edge belongs to; invalid for a dead edge or an edge on no quad. Always current.
  [[nodiscard]] SheetId sheet_of(EdgeHandle e) const { return SheetId(sheet_labels_.id(e.index())); }
  /// The chord a quad belongs to; invalid for a dead quad or a quad on no hex. Always current.
  [[nodiscard]] ChordId chord_of(QuadHandle q) const { return ChordId(chord_labels_.id(q.index())); }
  /// Live sheets and chords; always current.
  [[nodiscard]] std::size_t num_sheets() const { return live_sheets_; }
  [[nodiscard]] std::size_t num_chords() const { return live_chords_; }
  /// The sheet intersection graph: which sheets cross which, along which chords, sorted by (first, second).
  /// Requires is_fresh().
  [[nodiscard]] std::vector<SheetCrossing> crossings() const;

  /// False after an update_dual that changed something, until refresh.
  [[nodiscard]] bool is_fresh() const { return stale_sheets_.empty() && stale_chords_.empty() && canonical_; }
  /// Recomputes the stale sheets and chords from `topology` (the one last given to update_dual) and
  /// renumbers all canonically: afterwards *this == HexDual::build(topology). Time: the sizes of the stale
  /// sheets and chords, plus O(number of sheets + chords) for the renumbering.
  void refresh(const HexTopology& topology);

  /// Bytes held (capacity), for memory benchmarks.
  [[nodiscard]] std::size_t memory_bytes() const;

  /// Same sheets, same chords (ids and contents), same sheet_of and chord_of for every handle. Both must
  /// be fresh.
  friend bool operator==(const HexDual& a, const HexDual& b);

 private:
  friend class DualUpdater;  // dual_update.cpp

  void require_fresh() const;

  std::vector<Sheet> sheets_;  // by id; an unused id (after update_dual) has an invalid Sheet::id
  std::vector<Chord> chords_;
  dual_detail::ClassLabels sheet_labels_;  // edges -> sheet ids
  dual_detail::ClassLabels chord_labels_;  // quads -> chord ids
  std::vector<std::uint32_t> chord_min_quad_;  // by chord id: its smallest quad (the canonical order)
  std::vector<std::uint32_t> stale_sheets_;      // ids to recompute (each once)...
  std::vector<std::uint32_t> stale_sheet_seed_;  // ...by id: a live edge of it, or none
  std::vector<std::uint32_t> free_sheet_ids_;    // unused ids, given to new sheets first
  std::vector<std::uint32_t> stale_chords_;      // the same for chords (seeds are quads)
  std::vector<std::uint32_t> stale_chord_seed_;
  std::vector<std::uint32_t> free_chord_ids_;
  std::size_t live_sheets_ = 0;
  std::size_t live_chords_ = 0;
  bool canonical_ = true;  // ids are those of a rebuild
  // The arena of the built lists. Declared last so that a move assignment drops the old lists before the
  // old arena; the destructor drops the lists first (hex_dual.cpp). Shared only to keep copying simple: a
  // copy's lists are on the heap and never use it.
  std::shared_ptr<HugePageArena> lists_arena_;
};

/// Throws std::invalid_argument, starting with `what`, when `dual` names an entity that `topology` does not
/// have alive, or misses one it has: a dual built before an edit and not updated since (HexDual does not know
/// its mesh). What reads a mesh through a dual (export, sheet diagrams) checks this first; linear time.
/// Requires dual.is_fresh().
void require_dual_of(const HexTopology& topology, const HexDual& dual, const char* what);
/// The same for one sheet's edges and the quads and hexes at them: time the sheet's size.
void require_sheet_of(const HexTopology& topology, const HexDual& dual, SheetId sheet, const char* what);

}  // namespace hexdual
