// all_or_nothing: runs an edit of a HexMesh so that it either completes or leaves the mesh exactly as it was.
//
// Operations check every precondition before their first edit, so a refused call never starts editing.
// This is the second line of defence: the edit runs with an EditLog attached, and if anything throws
// half-way (a bug, an allocation failure, a later step of a flip that is refused) the log is undone,
// handles included, and the exception goes on. Undoing allocates nothing (deleted entities keep their
// slots), so it cannot fail in turn; then the slots the run added are given back, so the next entities get
// the handles they would have had without the failed run.
// An outer log attached to the mesh (a journal's) receives the edits of a successful run.
// A successful outermost run then carries quad labels to the boundary quads it made (carry_quad_labels),
// as part of the same run, and counts the labels it could not carry into the result's TopologyChange; a
// run nested in another (the operations of a flip) leaves that to the outermost one, which sees all edits.
// all_or_nothing_in_steps runs a sequence of operations (a script) all or nothing as one run, each of them
// carrying its labels at its end as it would alone, so that the whole gives what they give one by one.
#pragma once

#include <utility>
#include <vector>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/carry_quad_labels.h"

namespace hexdual {

namespace detail {

template <class Edit>
auto run_all_or_nothing(HexMesh& mesh, Edit&& edit, bool in_steps) -> decltype(edit()) {
  EditLog* outer = mesh.edit_log();
  // Carries labels at its end: alone, or as a step of a run in steps; not inside a plain run (a flip's).
  const bool carries = outer == nullptr || !outer->is_run() || outer->runs_in_steps();
  const HexTopology::Capacities before = mesh.topology().capacities();
  EditLog local;
  local.mark_as_run(outer != nullptr && outer->is_run() ? outer : nullptr, in_steps);
  mesh.set_edit_log(&local);
  try {
    auto result = std::forward<Edit>(edit)();
    if (carries) {
      const std::vector<int> lost = carry_quad_labels(mesh, local);
      // Added to those the edit counted itself (a refinement inside the run carries the edits before it).
      // A step of a run in steps also carries what the runs it is nested in did before it, not yet carried.
      const auto add_to = [&](std::vector<int>& counted) { counted.insert(counted.end(), lost.begin(), lost.end()); };
      if constexpr (requires { result.lost_quad_labels; }) add_to(result.lost_quad_labels);
      else if constexpr (requires { result.change.lost_quad_labels; }) add_to(result.change.lost_quad_labels);
    }
    if (outer != nullptr) outer->append(local);  // may run out of memory: still inside the try
    mesh.set_edit_log(outer);
    return result;
  } catch (...) {
    mesh.set_edit_log(nullptr);
    undo_edits(mesh, local);
    mesh.release_deleted_tail(before);
    mesh.set_edit_log(outer);
    throw;
  }
}

}  // namespace detail

template <class Edit>
auto all_or_nothing(HexMesh& mesh, Edit&& edit) -> decltype(edit()) {
  return detail::run_all_or_nothing(mesh, std::forward<Edit>(edit), false);
}

/// As all_or_nothing, for an edit made of operations (each an all_or_nothing run, e.g. apply_operation):
/// each carries the quad labels of its own edits at its end, as it would run alone.
template <class Edit>
auto all_or_nothing_in_steps(HexMesh& mesh, Edit&& edit) -> decltype(edit()) {
  return detail::run_all_or_nothing(mesh, std::forward<Edit>(edit), true);
}

}  // namespace hexdual
