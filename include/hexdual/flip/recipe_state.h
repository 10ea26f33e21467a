// RecipeState: a flip side as a recipe works on it, with the recipe's vertex names (see flip_recipe.h).
//
// It resolves a step's entities, named by their vertices, to handles of its own mesh, applies the step,
// and names the vertices the step creates. New names are n1, n2, ... in this order:
//   ap, fs        one new vertex per vertex of the quad, in the order the step writes the quad's vertices
//                 (AP's a' is joined to a by an edge; FS's a* sits on the cap of the ring opposite a)
//   oc, oc-patch  one copy per split vertex (a vertex inside the patch that survives), in the order the
//                 step first writes the originals
// and describe() turns a step given by handles back into names, so that sequences found by a search or
// derived by reverse_flip_recipe become recipes. Resolution is exact: when a step's names fit several
// places on which the operation is legal, they count as one place (the first is taken) only when every one
// of them gives the same mesh up to an isomorphism fixing the boundary, as the two hexes of one pillow do
// for ap-inverse; otherwise the step is refused as ambiguous.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexdual/flip/flip_recipe.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

class RecipeState {
 public:
  /// The side `side` as make_bern_flip_side builds it, its vertices named v1, v2, ...
  explicit RecipeState(std::string_view side);

  [[nodiscard]] const std::string& side() const { return side_; }
  [[nodiscard]] const HexMesh& mesh() const { return mesh_; }
  /// The name of a live vertex ("v3", "n12").
  [[nodiscard]] const std::string& name(VertexHandle v) const { return names_.at(v.index()); }
  /// The live vertex with this name; throws std::invalid_argument naming it.
  [[nodiscard]] VertexHandle vertex(std::string_view name) const;

  /// The step with its entities resolved to ids of mesh(). Throws OperationError: "entity-exists" (no
  /// entity on those vertices), "unambiguous-selection" (several legal places), or the precondition that
  /// fails on the only candidate.
  [[nodiscard]] OperationCall resolve(const RecipeStep& step) const;
  /// Resolves and applies the step, names the vertices it creates; all-or-nothing.
  TopologyChange apply(const RecipeStep& step);
  /// The step that names `call`'s entities (ids of mesh()) so that resolve() gives `call` back; throws
  /// OperationError("describe", ...) when no such naming exists.
  [[nodiscard]] RecipeStep describe(const OperationCall& call) const;

 private:
  void name_new_vertices(const RecipeStep& step, const TopologyChange& change,
                         const std::vector<VertexHandle>& split_before);

  std::string side_;
  HexMesh mesh_;
  std::vector<std::string> names_;  // by vertex handle index; empty for dead vertices
  std::size_t next_new_name_ = 1;
};

}  // namespace hexdual
