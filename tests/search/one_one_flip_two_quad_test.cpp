// The (1,1)-(1,1) flip with the two-quad Open-Collapse alone. The 6-operation scripts found with the 2+2
// patch OC (tests/search/data/flip_11a_to_11b.txt and flip_11b_to_11a.txt) are refined step by step: each
// step is replaced by the shortest sequence of two-quad operations of its own kind that reaches the same
// state (boundary fixed). Every patch OC turns out to be exactly two two-quad OCs, so the flip is a
// composition of 9 operations of AP, FS and the two-quad OC; docs/search.md records that none of 8 or
// fewer exists (exhaustive search, too slow for the suite). The refined scripts are stored
// (flip_11a_to_11b_two_quad_oc.txt, flip_11b_to_11a_two_quad_oc.txt) and checked here against the other side
// as the 4-cube builds it.
#include <gtest/gtest.h>

#include <string>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/search/composition_search.h"
#include "search/search_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

std::string read_data(const std::string& name) { return test::project_file("tests/search/data/" + name); }

// The two-quad operations of the same kind as `call` (OC for a patch OC).
OperationSet same_kind(const OperationCall& call) {
  if (call.name.starts_with("ap")) return OperationSet::parse("ap");
  if (call.name.starts_with("fs")) return OperationSet::parse("fs");
  return OperationSet::parse("oc");
}

struct Refinement {
  std::string script;                 // the refined sequence, ids valid on the side as generated, with names
  std::vector<std::size_t> lengths;   // how many two-quad operations replace each step
};

// Replaces each step of `script` on side `from` by a shortest sequence of two-quad operations of its kind
// that reaches the state the step reaches, with the boundary fixed (at most `max_per_step` of them).
Refinement refine(const std::string& from, const std::string& script, int max_per_step) {
  Refinement refinement;
  HexMesh original = make_bern_flip_side(from);  // the script's own states
  HexMesh refined = make_bern_flip_side(from);   // the refined states, isomorphic to them
  for (const OperationCall& call : parse_script(script)) {
    apply_operation(original, call);
    CompositionSearchOptions options;
    options.operations = same_kind(call);
    options.max_depth = max_per_step;
    const CompositionResult result = find_composition(refined, original, options);
    if (!result.found) {
      ADD_FAILURE() << from << ": no " << max_per_step << " or fewer two-quad operations replace a step";
      return refinement;
    }
    for (const Move& move : result.moves) {
      apply_move(refined, move);
      const std::string line = script_line(move);
      refinement.script += line + std::string(line.size() < 40 ? 40 - line.size() : 1, ' ') + "# " +
                           move_name(move) + "\n";
    }
    refinement.lengths.push_back(result.moves.size());
  }
  return refinement;
}

std::string without_comments(const std::string& script) {
  std::string text;
  for (const OperationCall& call : parse_script(script)) text += call.text + "\n";
  return text;
}

using test::expect_script_reaches;

void expect_two_quad_only(const std::string& script, std::size_t length) {
  const std::vector<OperationCall> calls = parse_script(script);
  EXPECT_EQ(calls.size(), length);
  for (const OperationCall& call : calls) EXPECT_NE(call.name, "oc-patch") << call.text;
}

// Each 2+2 patch OC of the stored scripts is two two-quad OCs, and no single one (a shortest search), as
// Figure 14's 4-quad patch is an OC1 then an OC2; FS and AP^-1 stay one operation each.
TEST(OneOneFlipTwoQuad, EachPatchOpenCollapseIsTwoTwoQuadOpenCollapses) {
  for (const auto& [from, file] : {std::pair{"11a", "flip_11a_to_11b.txt"}, {"11b", "flip_11b_to_11a.txt"}}) {
    const Refinement refinement = refine(from, read_data(file), 3);
    EXPECT_EQ(refinement.lengths, (std::vector<std::size_t>{1, 2, 2, 2, 1, 1})) << from;
    EXPECT_EQ(without_comments(refinement.script), without_comments(read_data(std::string("flip_") + from + "_to_" +
                                                            (from == std::string("11a") ? "11b" : "11a") +
                                                            "_two_quad_oc.txt")))
        << "the stored refined script differs from the refinement:\n" << refinement.script;
  }
}

// The stored 9-operation scripts, replayed by the apply path, turn each side into the other as the 4-cube
// builds it, with AP, FS and the two-quad OC only.
TEST(OneOneFlipTwoQuad, NineOperationScriptsTurnEachSideIntoTheOther) {
  const std::string forward = read_data("flip_11a_to_11b_two_quad_oc.txt");
  expect_two_quad_only(forward, 9);
  expect_script_reaches("11a", "11b", forward);
  const std::string back = read_data("flip_11b_to_11a_two_quad_oc.txt");
  expect_two_quad_only(back, 9);
  expect_script_reaches("11b", "11a", back);
}

}  // namespace
}  // namespace hexdual
