#include "hexdual/flip/reverse_flip_recipe.h"

#include "hexdual/flip/recipe_state.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/open_collapse_candidates.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {

namespace {

/// The call `name` on `entities` by id; for oc-patch the first `kept` of them are the kept group.
OperationCall call_on(std::string name, std::vector<std::pair<EntityKind, std::uint32_t>> entities,
                      std::size_t kept = 0) {
  OperationCall call;
  call.name = std::move(name);
  call.kept_count = kept;
  call.text = call.name;
  for (const auto& [kind, id] : entities) {
    EntitySelector s;
    s.kind = kind;
    s.id = id;
    s.text = (kind == EntityKind::quad ? "quad:" : "hex:") + std::to_string(id);
    if (kept > 0 && call.arguments.size() == kept) call.text += " /";
    call.text += " " + s.text;
    call.arguments.push_back(std::move(s));
  }
  return call;
}

// Every call of the kind that undoes `forward_operation`, on the entities of `mesh`.
std::vector<OperationCall> undoing_calls(const HexMesh& mesh, const std::string& forward_operation) {
  const HexTopology& t = mesh.topology();
  std::vector<OperationCall> calls;
  if (forward_operation == "ap") {
    for (HexHandle h : t.hexes()) calls.push_back(call_on("ap-inverse", {{EntityKind::hex, h.index()}}));
  } else if (forward_operation == "ap-inverse" || forward_operation == "fs" || forward_operation == "fs-inverse") {
    const std::string name = forward_operation == "ap-inverse" ? "ap"
                             : forward_operation == "fs"       ? "fs-inverse"
                                                               : "fs";
    for (QuadHandle q : t.quads()) calls.push_back(call_on(name, {{EntityKind::quad, q.index()}}));
  } else if (forward_operation == "oc" || forward_operation == "oc-inverse") {
    for (QuadHandle a : t.quads())
      for (QuadHandle b : t.quads())
        if (a != b) calls.push_back(call_on("oc", {{EntityKind::quad, a.index()}, {EntityKind::quad, b.index()}}));
  } else if (forward_operation == "oc-patch") {
    // Recipes use 2+2 patches, whose inverses are 2+2 patches too (ops/open_collapse_candidates.h).
    for (const OpenCollapsePatch& p : two_by_two_patch_candidates(t))
      calls.push_back(call_on("oc-patch",
                              {{EntityKind::quad, p.kept[0].index()}, {EntityKind::quad, p.kept[1].index()},
                               {EntityKind::quad, p.merged[0].index()}, {EntityKind::quad, p.merged[1].index()}},
                              2));
  } else {
    throw OperationError("reverse-recipe", "reversible-step", "'" + forward_operation + "' steps are not reversed yet");
  }
  return calls;
}

}  // namespace

FlipRecipe reverse_flip_recipe(const FlipRecipe& forward) {
  RecipeState state(forward.from);
  std::vector<HexMesh> states{state.mesh()};
  for (const RecipeStep& step : forward.steps) {
    (void)state.apply(step);
    states.push_back(state.mesh());
  }
  FlipRecipe reverse;
  reverse.from = std::string(bern_flip_other_side(forward.from));
  reverse.comment = "The way back of the recipe from " + forward.from + ", derived by reverse_flip_recipe.\n";
  RecipeState back(reverse.from);
  if (!find_isomorphism_fixing_boundary(back.mesh(), states.back(), 1e-9))
    throw OperationError("reverse-recipe", "recipe-ends-in-other-side",
                         "the recipe from " + forward.from + " does not end in side " + reverse.from);
  for (std::size_t i = forward.steps.size(); i-- > 0;) {
    bool found = false;
    for (const OperationCall& call : undoing_calls(back.mesh(), forward.steps[i].operation)) {
      HexMesh trial = back.mesh();
      try {
        (void)apply_operation(trial, call);
      } catch (const OperationError&) {
        continue;
      }
      if (!find_isomorphism_fixing_boundary(trial, states[i], 1e-9)) continue;
      RecipeStep step;
      try {
        step = back.describe(call);
      } catch (const OperationError&) {
        continue;  // a place the recipe's names cannot single out: try the next
      }
      (void)back.apply(step);
      reverse.steps.push_back(std::move(step));
      found = true;
      break;
    }
    if (!found)
      throw OperationError("reverse-recipe", "undo-found",
                           "no operation undoes step " + std::to_string(forward.steps[i].line) + " '" +
                               format_recipe_step(forward.steps[i]) + "'");
  }
  return reverse;
}

}  // namespace hexdual
