// The recipes of data/flips/, compiled in by CMake as the table in flip_recipe_data.inc.
#include <string_view>
#include <utility>

#include "hexdual/flip/flip_recipe.h"
#include "hexdual/generate/bern_flip.h"

namespace hexdual {

namespace {

struct RecipeText {
  std::string_view side;
  std::string_view text;
};

constexpr RecipeText recipe_texts[] = {
#include "flip_recipe_data.inc"
};

}  // namespace

std::optional<FlipRecipe> builtin_flip_recipe(std::string_view side) {
  (void)bern_flip_other_side(side);  // throws for a name that is not a side
  for (const RecipeText& r : recipe_texts)
    if (r.side == side) return parse_flip_recipe(r.text);
  return std::nullopt;
}

}  // namespace hexdual
