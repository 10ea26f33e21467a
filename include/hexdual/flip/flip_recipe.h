// Flip recipes: the sequence of dual operations (AP, OC, FS and their inverses) that turns one side of a
// Bern flip into the other, with every place named relative to the configuration, never by handle number.
//
// A recipe starts from a side as make_bern_flip_side builds it (generate/bern_flip.h). Its vertices are named
// v1, v2, ... in that side's numbering (vN is handle N - 1; docs/bern-flips.md); every vertex a step creates gets the
// next name n1, n2, ... in an order fixed by the operation (RecipeState::apply says which). A step names its
// entities by these vertices:
//   quad(v1 v3 v7 v5)            the quad on those 4 vertices; ":boundary" or ":interior" picks one of
//                                several quads on one vertex set (an atomic pillow leaves two)
//   hex(v1 v5 v7 v3 v2 v6 v8 v4) the hex on those 8 vertices (either hex of a pillow, for ap-inverse)
// A recipe file holds "from SIDE" and one step a line, as `hexdual apply --script` takes them ('#' starts a
// comment):
//   from 30
//   ap quad(v1 v2 v4 v3)
//   fs quad(v1 v2 v4 v3):interior
//   oc quad(...):boundary quad(...)         (the second quad merges into the first)
//   oc-patch quad(...) quad(...) / quad(...) quad(...)
// Operation names are those of ops/operation_call.h: ap, ap-inverse, fs, fs-inverse, oc, oc-inverse, oc-patch.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexdual {

/// An entity of a recipe step, named by its vertices.
struct RecipeEntity {
  enum class Kind { quad, hex };
  enum class Where { any, boundary, interior };
  Kind kind = Kind::quad;
  std::vector<std::string> vertices;  ///< 4 names for a quad (in cyclic order), 8 for a hex
  Where where = Where::any;
};

struct RecipeStep {
  std::string operation;               ///< ap, ap-inverse, fs, fs-inverse, oc, oc-inverse, oc-patch
  std::vector<RecipeEntity> entities;  ///< for oc-patch: the kept group, then the merged group
  std::size_t kept_count = 0;          ///< oc-patch: how many entities are in the kept group
  std::size_t line = 0;                ///< 1-based line in the recipe text, 0 when made in code
};

struct FlipRecipe {
  std::string from;  ///< the side it starts from: "30", "03", ..., "11a", "00b"
  std::vector<RecipeStep> steps;
  std::string comment;  ///< the text of the comment lines before "from", without '#'
};

/// Parses a recipe. Throws ScriptError (ops/operation_call.h), "line N: what is wrong" (unknown operation,
/// a bad entity, a missing or unknown "from" side, a wrong number of entities).
[[nodiscard]] FlipRecipe parse_flip_recipe(std::string_view text);
/// The recipe as text that parse_flip_recipe reads back to the same recipe.
[[nodiscard]] std::string format_flip_recipe(const FlipRecipe& recipe);
/// One step as a line of recipe text, e.g. "oc quad(v3 v10 v14 v7):boundary quad(n4 n3 v14 v7)".
[[nodiscard]] std::string format_recipe_step(const RecipeStep& step);

/// The recipe that ships with the library for the flip that starts from `side` (data/flips/SIDE.recipe),
/// or nullopt when none is known (the (1,1)-(1,1) flip, see docs/flips.md). Throws std::invalid_argument
/// for a name that is not a side.
[[nodiscard]] std::optional<FlipRecipe> builtin_flip_recipe(std::string_view side);

}  // namespace hexdual
