// Pieces of dual extraction shared by the whole-mesh build (hex_dual.cpp) and the local update
// (dual_update.cpp), so that both define every sheet and chord by the same rules.
#pragma once

#include <array>
#include <cstdint>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/topology/hex_topology.h"

namespace hexdual::dual_detail {

inline constexpr std::uint32_t invalid_index = Handle<EdgeTag>::invalid_index;

/// One edge of each of the hex's 3 directions: two adjacent sides of its z- face, and an edge of its x-
/// face that joins its bottom to its top.
[[nodiscard]] std::array<EdgeHandle, 3> hex_direction_edges(const HexTopology& topology, HexHandle h);

/// For the pair of opposite sides p (sides p and p+2) of quad q: 1 when an orientation of the two edges
/// makes them parallel exactly when it gives them different reference directions (the reference direction
/// of an edge runs from its smaller vertex handle to its larger one), 0 when it gives them the same.
[[nodiscard]] inline std::uint8_t pair_parity(const std::array<VertexHandle, 4>& v, int p) {
  const auto against = [&](int i) { return static_cast<std::uint8_t>(v[i] > v[(i + 1) % 4]); };
  return static_cast<std::uint8_t>(1U ^ against(p) ^ against(p + 2));
}

/// The chord through quad q (live, on at least one hex) in its canonical order (see Chord), with quads,
/// hexes, closed and self_intersecting set; id and sheets are left for the caller.
[[nodiscard]] Chord extract_chord(const HexTopology& topology, QuadHandle q);

/// The sheet through edge e (live, on at least one quad), every field but id set, by a walk over the
/// sheet alone: time proportional to the sheet.
[[nodiscard]] Sheet extract_sheet(const HexTopology& topology, EdgeHandle e);

/// Walks a chord from quad `start` into hex `h` until it reaches a boundary quad or comes back to
/// `start`; appends to chord.quads/hexes and sets chord.closed. Stops after `limit` quads (malformed input).
void walk_chord(const HexTopology& topology, QuadHandle start, HexHandle h, Chord& chord, std::size_t limit);

}  // namespace hexdual::dual_detail
