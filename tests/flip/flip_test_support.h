// Helpers for the flip tests.
#pragma once

#include <string>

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

}  // namespace hexdual::test
