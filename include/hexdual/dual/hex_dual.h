// HexDual: the sheets and chords of a hex mesh (its dual surfaces and dual curves), and how they meet.
//
// A sheet is a class of edges linked by "opposite edge in a quad"; a chord is a class of quads linked by
// "opposite quad in a hex" (paper, section 2.1). Both are found in time linear in the mesh. Ids are dense
// and stable: sheets are numbered by their smallest edge handle, chords by their smallest quad handle, so the
// same mesh always gives the same ids.
//
// A sheet seen as a surface (its sheet diagram): a vertex per (hex, direction) it crosses and per boundary
// quad it meets, an edge per (quad, pair of opposite edges) it crosses and per boundary edge it contains, a
// 2-cell per edge. Its Euler characteristic, boundary loops and orientability are those of that surface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

struct SheetTag {};
struct ChordTag {};
using SheetId = Handle<SheetTag>;
using ChordId = Handle<ChordTag>;

struct Chord {
  ChordId id;
  /// The quads in order along the chord; hexes[i] lies between quads[i] and quads[i+1] (and for a closed
  /// chord hexes.back() between quads.back() and quads.front()). An open chord starts and ends on boundary
  /// quads.
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;
  bool closed = false;             ///< a cycle, meeting no boundary
  bool self_intersecting = false;  ///< passes through some hex twice
  std::array<SheetId, 2> sheets;   ///< the two sheets it lies on (equal when a sheet crosses itself there)
};

struct Sheet {
  SheetId id;
  std::vector<EdgeHandle> edges;
  std::vector<HexHandle> hexes;    ///< each hex it crosses, once, sorted
  std::vector<QuadHandle> quads;   ///< each quad it crosses, once, sorted
  bool meets_boundary = false;     ///< some of its edges are on the boundary
  bool self_intersecting = false;  ///< crosses some hex in two or three directions
  int boundary_loops = 0;          ///< boundary curves of the sheet as a surface
  long long euler_characteristic = 0;  ///< V - E + F of the sheet as a surface
  bool orientable = true;          ///< false for a Moebius band or a Boy surface
  /// Closed: meets no boundary (a sphere, a torus, a Boy surface...).
  [[nodiscard]] bool closed() const { return !meets_boundary; }
};

/// Two sheets crossing along a chord.
struct SheetCrossing {
  SheetId first;   ///< first <= second
  SheetId second;
  std::vector<ChordId> chords;
};

class HexDual {
 public:
  /// Extracts every sheet and chord of the mesh; linear time.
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

 private:
  std::vector<Sheet> sheets_;
  std::vector<Chord> chords_;
  std::vector<SheetId> edge_sheet_;  // by edge index
  std::vector<ChordId> quad_chord_;  // by quad index
};

}  // namespace hexdual
