#include "hexdual/ops/open_collapse_candidates.h"

#include <algorithm>
#include <array>
#include <set>

namespace hexdual {

bool quads_share_a_hex(const HexTopology& t, QuadHandle a, QuadHandle b) {
  for (HexHandle x : t.quad_hexes(a))
    if (x.is_valid() && (t.quad_hexes(b)[0] == x || t.quad_hexes(b)[1] == x)) return true;
  return false;
}

namespace {

// The image under the reflection that maps quad b onto quad a fixing their shared edge e: for each side
// of b, the side of a it lands on (-1 when b and a do not both contain e).
std::array<int, 4> reflection_sides(const HexTopology& t, QuadHandle b, QuadHandle a, EdgeHandle e) {
  std::array<int, 4> side{-1, -1, -1, -1};
  const int ib = t.local_edge(b, e);
  const int ia = t.local_edge(a, e);
  if (ib < 0 || ia < 0) return side;
  // Side ib of b runs from vertex ib to ib+1; the same edge in a may run either way.
  const bool same_direction = t.quad_vertex(b, ib) == t.quad_vertex(a, ia);
  for (int i = 0; i < 4; ++i) side[(ib + i) % 4] = same_direction ? (ia + i) % 4 : (ia - i + 4) % 4;
  return side;
}

}  // namespace

std::vector<OpenCollapsePatch> two_by_two_patch_candidates(const HexTopology& t) {
  std::vector<OpenCollapsePatch> out;
  std::set<std::array<std::uint32_t, 4>> seen;
  for (QuadHandle a1 : t.quads()) {
    const auto edges_a1 = t.quad_edges(a1);
    for (EdgeHandle shared_a : edges_a1)
      for (QuadHandle a2 : t.quads_at_edge(shared_a)) {
        if (a2 == a1) continue;
        for (EdgeHandle e : edges_a1) {
          if (t.local_edge(a2, e) >= 0) continue;  // e would lie on three quads of the patch
          for (QuadHandle b1 : t.quads_at_edge(e)) {
            if (b1 == a1 || b1 == a2 || quads_share_a_hex(t, a1, b1)) continue;
            const std::array<int, 4> side = reflection_sides(t, b1, a1, e);
            for (int i = 0; i < 4; ++i) {
              if (edges_a1[side[i]] != shared_a) continue;
              for (QuadHandle b2 : t.quads_at_edge(t.quad_edges(b1)[i])) {
                if (b2 == b1 || b2 == a1 || b2 == a2 || quads_share_a_hex(t, a2, b2)) continue;
                const std::array<std::uint32_t, 4> key{
                    std::min(a1.index(), a2.index()), std::max(a1.index(), a2.index()),
                    std::min(b1.index(), b2.index()), std::max(b1.index(), b2.index())};
                if (seen.insert(key).second) out.push_back({{a1, a2}, {b1, b2}, {}, HexHandle()});
              }
            }
          }
        }
      }
  }
  return out;
}

}  // namespace hexdual
