// reverse_flip_recipe: the recipe for the way back, derived from a recipe for the way there.
//
// Run forward, the recipe passes through states S0 (its side), S1, ..., Sn (the other side). Starting from
// the other side as make_bern_flip_side builds it, each step back is found by trying every operation of
// the kind that undoes forward step i (AP^-1 for AP and back, FS^-1 for FS and back, OC for OC: OC3 undoes
// OC1, OC2 undoes OC2; a 2+2 patch OC for a 2+2 patch OC, ops/open_collapse_candidates.h) and keeping the
// first whose result is isomorphic to S(i-1) with the boundary fixed; it is then written with the names of
// the other side (RecipeState::describe). The result is exact: the reverse recipe provably ends in the
// recipe's side. Patch steps with groups of other sizes are not reversed yet.
#pragma once

#include "hexdual/flip/flip_recipe.h"

namespace hexdual {

/// Throws OperationError("reverse-recipe", ...) when a step cannot be reversed.
[[nodiscard]] FlipRecipe reverse_flip_recipe(const FlipRecipe& forward);

}  // namespace hexdual
