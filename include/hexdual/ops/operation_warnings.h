// operation_warnings: what a user should hear before an operation runs, though it may run.
//
// - A point selector far outside the entity nearest to it (its centroid more than twice the entity's radius
//   away): "quad@9,9,9" on a unit mesh still picks a quad, probably not the one meant (a typo, or another
//   mesh's coordinates).
// - A face shrink that no geometry can make valid (face_shrink_obstacle.h): its topology is legal, but
//   smoothing will spend its rounds in vain. Nothing for one whose preconditions fail: its refusal says why.
// The CLI prints them on stderr; the Python module gives them as warnings.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/operation_call.h"

namespace hexdual {

/// For a point selector (other than a vertex's) whose point lies more than twice the nearest entity's
/// radius from its centroid: "'quad@9,9,9' is 12.1 from the nearest quad (quad:4), far outside it (its
/// radius is 0.707)". Nothing for ids, file numbers, points near their entity, and selectors that select
/// nothing (the operation reports those).
[[nodiscard]] std::optional<std::string> far_point_warning(const HexMesh& mesh, const EntitySelector& selector);

/// The far-point warnings of the call's arguments in order, then, for a face shrink whose quad has a
/// face_shrink_obstacle, "fs quad:12: " and the obstacle described. File numbers must be resolved
/// (resolve_file_number) first.
[[nodiscard]] std::vector<std::string> operation_warnings(const HexMesh& mesh, const OperationCall& call);

}  // namespace hexdual
