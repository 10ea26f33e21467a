// The way back of every built-in recipe, derived by reverse_flip_recipe (those with 2+2 patch OCs, 11a and
// 11b, included): run from the other side, it must end in a state isomorphic, boundary fixed, to the
// recipe's side as the 4-cube construction builds it, undoing the steps in reverse order.
#include "hexdual/flip/reverse_flip_recipe.h"

#include <gtest/gtest.h>

#include <map>

#include "hexdual/flip/recipe_state.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"

namespace hexdual {
namespace {

// The operation that undoes each kind of step.
const std::map<std::string, std::string> undoing{{"ap", "ap-inverse"}, {"ap-inverse", "ap"},   {"fs", "fs-inverse"},
                                                 {"fs-inverse", "fs"}, {"oc", "oc"},          {"oc-inverse", "oc"},
                                                 {"oc-patch", "oc-patch"}};

class ReverseFlipRecipe : public ::testing::TestWithParam<std::string> {};

TEST_P(ReverseFlipRecipe, EndsInTheRecipesSideUndoingEachStep) {
  const std::string side = GetParam();
  const std::optional<FlipRecipe> forward = builtin_flip_recipe(side);
  ASSERT_TRUE(forward.has_value());
  const FlipRecipe back = reverse_flip_recipe(*forward);
  EXPECT_EQ(back.from, bern_flip_other_side(side));
  ASSERT_EQ(back.steps.size(), forward->steps.size());
  RecipeState state(back.from);
  for (std::size_t i = 0; i < back.steps.size(); ++i) {
    const RecipeStep& forward_step = forward->steps[forward->steps.size() - 1 - i];
    EXPECT_EQ(back.steps[i].operation, undoing.at(forward_step.operation)) << "step " << i + 1;
    (void)state.apply(back.steps[i]);
  }
  EXPECT_TRUE(find_isomorphism_fixing_boundary(state.mesh(), make_bern_flip_side(side), 1e-9).has_value());
}

INSTANTIATE_TEST_SUITE_P(EveryBuiltinRecipe, ReverseFlipRecipe,
                         ::testing::Values("30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a",
                                           "00b"));

}  // namespace
}  // namespace hexdual
