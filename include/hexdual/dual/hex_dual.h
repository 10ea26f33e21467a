// HexDual: the sheets and chords of a hex mesh (its dual surfaces and dual curves), and how they meet.
//
// A sheet is a class of edges linked by "opposite edge in a quad"; a chord is a class of quads linked by
// "opposite quad in a hex" (paper, section 2.1). Both are found in time linear in the mesh. Ids are dense
// and stable: sheets are numbered by their smallest edge handle, chords by their smallest quad handle, so the
// same mesh always gives the same ids. Every list in a Sheet or Chord is a function of the topology alone
// (see the order rules below), so two duals of the same topology compare equal (operator==), however they
// were obtained (HexDual::build, or update_dual in dual/dual_update.h).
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
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

struct SheetTag {};
struct ChordTag {};
using SheetId = Handle<SheetTag>;
using ChordId = Handle<ChordTag>;

struct TopologyChange;   // topology/topology_change.h
struct DualUpdateHints;  // dual/dual_update.h

struct Chord {
  ChordId id;
  /// The quads in order along the chord; hexes[i] lies between quads[i] and quads[i+1] (and for a closed
  /// chord hexes.back() between quads.back() and quads.front()). An open chord starts at the smaller of its
  /// two boundary quads and ends on the other; a closed chord starts at its smallest quad and leaves it
  /// through that quad's first hex (HexTopology::quad_hexes(q)[0]).
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;
  bool closed = false;             ///< a cycle, meeting no boundary
  bool self_intersecting = false;  ///< passes through some hex twice (through two pairs of its faces)
  /// The two sheets it lies on (the sheets of its quads' two pairs of opposite edges), sheets[0] <= sheets[1].
  /// Equal when a sheet crosses itself along this chord (then that sheet is self_intersecting).
  std::array<SheetId, 2> sheets;

  friend bool operator==(const Chord&, const Chord&) = default;
};

struct Sheet {
  SheetId id;
  std::vector<EdgeHandle> edges;   ///< sorted; edges.front() is the smallest, which gives the id order
  std::vector<HexHandle> hexes;    ///< each hex it crosses, once, sorted
  std::vector<QuadHandle> quads;   ///< each quad it crosses (has a pair of opposite edges in it), once, sorted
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

class HexDual {
 public:
  /// Extracts every sheet and chord of the mesh; linear time, flat arrays.
  [[nodiscard]] static HexDual build(const HexTopology& topology);

  [[nodiscard]] const std::vector<Sheet>& sheets() const { return sheets_; }
  [[nodiscard]] const std::vector<Chord>& chords() const { return chords_; }
  [[nodiscard]] const Sheet& sheet(SheetId s) const { return sheets_[s.index()]; }
  [[nodiscard]] const Chord& chord(ChordId c) const { return chords_[c.index()]; }
  /// The sheet an edge belongs to; invalid for a dead edge or an edge on no quad.
  [[nodiscard]] SheetId sheet_of(EdgeHandle e) const;
  /// The chord a quad belongs to; invalid for a dead quad or a quad on no hex.
  [[nodiscard]] ChordId chord_of(QuadHandle q) const;
  /// The sheet intersection graph: which sheets cross which, along which chords, sorted by (first, second).
  [[nodiscard]] std::vector<SheetCrossing> crossings() const;

  /// Bytes held (capacity), for memory benchmarks.
  [[nodiscard]] std::size_t memory_bytes() const;

  /// Same sheets, same chords (ids and contents), same sheet_of and chord_of for every handle.
  friend bool operator==(const HexDual& a, const HexDual& b);

 private:
  friend void update_dual(HexDual&, const HexTopology&, const TopologyChange&, const DualUpdateHints&);

  std::vector<Sheet> sheets_;
  std::vector<Chord> chords_;
  // Handles are looked up through the smallest element of their class, which does not change when other
  // sheets or chords are renumbered: sheet_of(e) = sheet_by_min_edge_[edge_min_edge_[e]]. That is what
  // lets update_dual renumber in O(sheets + chords) instead of rewriting every edge and quad.
  std::vector<std::uint32_t> edge_min_edge_;      // by edge index: smallest edge of its sheet, or invalid
  std::vector<std::uint32_t> sheet_by_min_edge_;  // by edge index: sheet id, valid at smallest edges
  std::vector<std::uint32_t> quad_min_quad_;      // by quad index: smallest quad of its chord, or invalid
  std::vector<std::uint32_t> chord_by_min_quad_;  // by quad index: chord id, valid at smallest quads
};

}  // namespace hexdual
