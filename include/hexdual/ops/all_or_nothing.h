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
#pragma once

#include <utility>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/carry_quad_labels.h"

namespace hexdual {

template <class Edit>
auto all_or_nothing(HexMesh& mesh, Edit&& edit) -> decltype(edit()) {
  EditLog* outer = mesh.edit_log();
  const bool outermost = outer == nullptr || !outer->is_run();
  EditLog local;
  local.mark_as_run(outermost ? nullptr : outer);
  const HexTopology::Capacities before = mesh.topology().capacities();
  mesh.set_edit_log(&local);
  try {
    auto result = std::forward<Edit>(edit)();
    if (outermost) {
      const std::vector<int> lost = carry_quad_labels(mesh, local);
      // Added to those the edit counted itself (a refinement inside the run carries the edits before it).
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

}  // namespace hexdual
