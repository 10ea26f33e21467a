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

std::size_t Journal::take_back(HexMesh& mesh) {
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
  return restored;
}

}  // namespace hexdual
