#include "hexdual/ops/journal.h"

#include <stdexcept>

namespace hexdual {

void Journal::undo(HexMesh& mesh) {
  if (!can_undo()) throw std::logic_error("journal: nothing to undo");
  undo_edits(mesh, steps_[done_ - 1].log);
  --done_;
}

void Journal::redo(HexMesh& mesh) {
  if (!can_redo()) throw std::logic_error("journal: nothing to redo");
  redo_edits(mesh, steps_[done_].log);
  ++done_;
}

void Journal::take_back(HexMesh& mesh) {
  undo(mesh);
  mesh.release_deleted_tail(steps_[done_].before);
  steps_.resize(done_);
}

}  // namespace hexdual
