#include "hexdual/ops/journal.h"

#include <stdexcept>
#include <string>

namespace hexdual {

void Journal::require_left_as_last_action(const HexMesh& mesh, const char* what) const {
  if (!left_as_last_action(mesh))
    throw std::logic_error(std::string("journal: cannot ") + what +
                           ": the mesh was edited outside the journal since its last step (entities were created "
                           "or deleted), so the steps' records no longer fit it");
}

void Journal::undo(HexMesh& mesh) {
  if (!can_undo()) throw std::logic_error("journal: nothing to undo");
  require_left_as_last_action(mesh, "undo");
  undo_edits(mesh, steps_[done_ - 1].log);
  --done_;
  last_shape_ = shape_of(mesh);
}

void Journal::redo(HexMesh& mesh) {
  if (!can_redo()) throw std::logic_error("journal: nothing to redo");
  require_left_as_last_action(mesh, "redo");
  redo_edits(mesh, steps_[done_].log);
  ++done_;
  last_shape_ = shape_of(mesh);
}

std::size_t Journal::take_back(HexMesh& mesh) {
  if (!can_undo()) throw std::logic_error("journal: nothing to take back");
  require_left_as_last_action(mesh, "take back");
  steps_.reserve(done_ + dropped_.size());  // before anything changes: restoring allocates nothing
  undo(mesh);
  mesh.release_deleted_tail(steps_[done_].before);
  const bool restore = dropped_by_ == done_ && steps_.size() == done_ + 1;
  steps_.resize(done_);
  std::size_t restored = 0;
  if (restore) {
    for (Step& step : dropped_) steps_.push_back(std::move(step));
    restored = dropped_.size();
  }
  dropped_.clear();
  last_shape_ = shape_of(mesh);  // release_deleted_tail gave slots back
  return restored;
}

}  // namespace hexdual
