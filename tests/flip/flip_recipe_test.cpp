// The recipes shipped in data/flips/: each turns its side, as built from the 4-cube, into the other side
// with the boundary fixed; the counts are those of the 4-cube table in ../shared/docs/bern-flips.md.
#include <gtest/gtest.h>

#include <map>

#include "hexdual/flip/flip_recipe.h"
#include "hexdual/flip/recipe_state.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_error.h"
#include "flip/flip_test_support.h"
#include "ops/ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::broken_incidences;
using test::counts;
using test::named_hexes;
using test::topology_errors;

// (vertices, edges, quads, hexes) of each side: the table of bern-flips.md.
const std::map<std::string, std::array<long long, 4>> side_counts{
    {"30", {8, 12, 6, 1}},    {"03", {16, 32, 24, 7}},  {"20", {12, 20, 11, 2}},  {"02", {16, 32, 23, 6}},
    {"10", {14, 25, 15, 3}},  {"01", {16, 31, 21, 5}},  {"21", {16, 28, 16, 3}},  {"12", {16, 32, 22, 5}},
    {"11a", {16, 30, 19, 4}}, {"11b", {16, 30, 19, 4}}, {"00a", {15, 28, 18, 4}}, {"00b", {15, 28, 18, 4}},
};

TEST(FlipRecipe, ParsesAndFormatsBackToTheSameText) {
  const std::string text =
      "# a comment\nfrom 21\nfs quad(v3 v7 v15 v11)\noc quad(v9 v1 v2 v10):boundary quad(n4 n1 v1 v9)\n"
      "oc-patch quad(v1 v2 v3 v4) / quad(v5 v6 v7 v8):interior\nap-inverse hex(v1 v2 v3 v4 v5 v6 v7 v8)\n";
  const FlipRecipe recipe = parse_flip_recipe(text);
  EXPECT_EQ(recipe.from, "21");
  ASSERT_EQ(recipe.steps.size(), 4u);
  EXPECT_EQ(recipe.steps[1].entities[0].where, RecipeEntity::Where::boundary);
  EXPECT_EQ(recipe.steps[2].kept_count, 1u);
  EXPECT_EQ(recipe.steps[3].entities[0].kind, RecipeEntity::Kind::hex);
  EXPECT_EQ(format_flip_recipe(recipe), text);
}

TEST(FlipRecipe, RefusesBadTextNamingTheLine) {
  auto message = [](const std::string& text) {
    try {
      (void)parse_flip_recipe(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("fs quad(v1 v2 v3 v4)\n").substr(0, 7), "line 1:");
  EXPECT_NE(message("from 44\n").find("line 1:"), std::string::npos);
  EXPECT_NE(message("from 30\nfly quad(v1 v2 v3 v4)\n").find("line 2: unknown operation 'fly'"), std::string::npos);
  EXPECT_NE(message("from 30\nfs quad(v1 v2 v3)\n").find("names 3 vertices, not 4"), std::string::npos);
  EXPECT_NE(message("from 30\nfs hex(v1 v2 v3 v4 v5 v6 v7 v8)\n").find("takes quads"), std::string::npos);
  EXPECT_NE(message("from 30\noc quad(v1 v2 v3 v4)\n").find("takes 2 entities"), std::string::npos);
  EXPECT_NE(message("from 30\nfs quad(v1 v2 v3 x4)\n").find("not a vertex name"), std::string::npos);
  EXPECT_NE(message("from 30\nfs quad(v1 v2 v3 v4):inside\n").find("unknown qualifier"), std::string::npos);
  EXPECT_NE(message("from 30\noc-patch quad(v1 v2 v3 v4) quad(v1 v2 v3 v5)\n").find("two non-empty groups"),
            std::string::npos);
  EXPECT_NE(message("# only a comment\n").find("no 'from SIDE' line"), std::string::npos);
}

// Runs the recipe on its side as built from the 4-cube, checking incidences after every step, and expects
// the other side's counts and the other side itself, with the boundary fixed.
void expect_recipe_reaches_other_side(const FlipRecipe& recipe) {
  const std::string& side = recipe.from;
  RecipeState state(side);
  EXPECT_EQ(counts(state.mesh()), side_counts.at(side));
  for (const RecipeStep& step : recipe.steps) {
    ASSERT_NO_THROW((void)state.apply(step)) << "step " << step.line << " '" << format_recipe_step(step)
                                            << "' on\n" << named_hexes(state);
    EXPECT_TRUE(broken_incidences(state.mesh()).empty());
  }
  const std::string other(bern_flip_other_side(side));
  EXPECT_EQ(counts(state.mesh()), side_counts.at(other)) << named_hexes(state);
  EXPECT_TRUE(topology_errors(state.mesh()).empty());
  EXPECT_TRUE(find_isomorphism_fixing_boundary(state.mesh(), make_bern_flip_side(other), 1e-9).has_value())
      << "the result of " << side << "'s recipe is not side " << other << ":\n" << named_hexes(state);
}

class BuiltinRecipe : public testing::TestWithParam<std::string> {};

TEST_P(BuiltinRecipe, TurnsItsSideIntoTheOtherWithTheBoundaryFixed) {
  const std::string side = GetParam();
  const std::optional<FlipRecipe> recipe = builtin_flip_recipe(side);
  ASSERT_TRUE(recipe.has_value()) << "no recipe for " << side;
  EXPECT_EQ(recipe->from, side);
  expect_recipe_reaches_other_side(*recipe);
}

INSTANTIATE_TEST_SUITE_P(Sides, BuiltinRecipe,
                         testing::Values("30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a", "00b"));

// data/flips/two-quad-oc/: the (1,1) flip with the two-quad OC only, 9 steps and no patch OC.
TEST(FlipRecipe, TwoQuadOpenCollapseRecipesOfTheOneOneFlipReachTheOtherSide) {
  for (const std::string side : {"11a", "11b"}) {
    const std::string text = test::project_file("data/flips/two-quad-oc/" + side + ".recipe");
    ASSERT_FALSE(text.empty()) << side;
    const FlipRecipe recipe = parse_flip_recipe(text);
    EXPECT_EQ(recipe.from, side);
    EXPECT_EQ(recipe.steps.size(), 9U);
    for (const RecipeStep& step : recipe.steps) EXPECT_EQ(format_recipe_step(step).find("oc-patch"), std::string::npos);
    expect_recipe_reaches_other_side(recipe);
  }
}

TEST(FlipRecipe, NamesAreStableAndDescribeInvertsResolve) {
  // AP's new vertices follow the written quad; describe gives back a step that resolves to the same call.
  RecipeState state("30");
  const FlipRecipe recipe = parse_flip_recipe("from 30\nap quad(v1 v5 v7 v3)\n");
  (void)state.apply(recipe.steps[0]);
  const HexTopology& t = state.mesh().topology();
  for (const auto& [old_name, new_name] : std::vector<std::pair<std::string, std::string>>{
           {"v1", "n1"}, {"v5", "n2"}, {"v7", "n3"}, {"v3", "n4"}}) {
    const VertexHandle a = state.vertex(old_name), b = state.vertex(new_name);
    bool joined = false;
    for (EdgeHandle e : t.edges_at_vertex(a)) joined |= t.edge_vertices(e)[0] == b || t.edge_vertices(e)[1] == b;
    EXPECT_TRUE(joined) << old_name << " and " << new_name;
  }
  const FlipRecipe next = parse_flip_recipe("from 30\nfs quad(v1 v5 v7 v3):interior\n");
  const OperationCall call = state.resolve(next.steps[0]);
  const RecipeStep described = state.describe(call);
  EXPECT_EQ(*state.resolve(described).arguments[0].id, *call.arguments[0].id);
  // Without the qualifier the two quads on v1 v5 v7 v3 are both legal places for FS? Only the interior one is.
  EXPECT_EQ(*state.resolve(parse_flip_recipe("from 30\nfs quad(v1 v5 v7 v3)\n").steps[0]).arguments[0].id,
            *call.arguments[0].id);
  // AP on either quad of v1 v5 v7 v3 gives the same result (two pillows in a row on H0): one place.
  EXPECT_NO_THROW((void)state.resolve(parse_flip_recipe("from 30\nap quad(v1 v5 v7 v3)\n").steps[0]));
}

TEST(FlipRecipe, DescribeRefusesWhatIsNoDualOperation) {
  // Recipes are compositions of the dual operations: a refinement or a dicing has no recipe step.
  const RecipeState state("30");
  for (const char* line : {"refine 2", "dice-sheet edge:0 2", "extract-sheet edge:0", "pillow hex:0"}) {
    OperationCall call = parse_operation(line);
    for (EntitySelector& argument : call.arguments) argument.id = 0;
    try {
      (void)state.describe(call);
      ADD_FAILURE() << line;
    } catch (const OperationError& error) {
      EXPECT_EQ(error.precondition(), "dual-operation") << line;
    }
  }
}

TEST(FlipRecipe, NamesThatFitPlacesWithDifferentResultsAreRefused) {
  // After AP on the quad two hexes share, FS on Q1 (next to H0) and on Q2 (next to H1) differ with the
  // boundary fixed: "fs quad(v2 v8 v11 v5)" is ambiguous.
  RecipeState state("20");
  (void)state.apply(parse_flip_recipe("from 20\nap quad(v2 v8 v11 v5)\n").steps[0]);
  try {
    (void)state.resolve(parse_flip_recipe("from 20\nfs quad(v2 v8 v11 v5):interior\n").steps[0]);
    FAIL() << "accepted an ambiguous name";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "unambiguous-selection");
  }
}

TEST(FlipRecipe, EverySideHasARecipeAndUnknownSidesAreRefused) {
  for (const std::string& side : bern_flip_side_names()) EXPECT_TRUE(builtin_flip_recipe(side).has_value()) << side;
  EXPECT_THROW((void)builtin_flip_recipe("44"), std::invalid_argument);
}

}  // namespace
}  // namespace hexdual
