// Helpers for the flip tests.
#pragma once

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "hexdual/flip/flip_place.h"
#include "hexdual/flip/recipe_state.h"

namespace hexdual::test {

/// The state a recipe leaves, every hex written by its vertex names (for failure messages).
inline std::string named_hexes(const RecipeState& state) {
  std::string text;
  const HexTopology& t = state.mesh().topology();
  for (HexHandle h : t.hexes()) {
    text += "  hex " + std::to_string(h.index()) + ":";
    for (VertexHandle v : t.hex_vertices(h)) text += " " + state.name(v);
    text += "\n";
  }
  return text;
}

inline std::vector<HexHandle> sorted(std::vector<HexHandle> hexes) {
  std::sort(hexes.begin(), hexes.end());
  return hexes;
}

/// The places of `side` with a hex among `near`, each once, in find_flip_places's order.
inline std::vector<FlipPlace> places_near(const HexMesh& mesh, const std::string& side,
                                          const std::vector<HexHandle>& near) {
  std::vector<FlipPlace> places;
  std::set<std::vector<HexHandle>> seen;
  for (HexHandle h : near) {
    const HexHandle containing[] = {h};
    for (FlipPlace& p : find_flip_places(mesh, side, containing))
      if (seen.insert(sorted(p.hexes)).second) places.push_back(std::move(p));
  }
  return places;
}

}  // namespace hexdual::test
