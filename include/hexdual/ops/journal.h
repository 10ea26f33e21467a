// Journal: a history of edits of one mesh that can be undone and redone, step by step.
//
// Each step is any all-or-nothing edit (an operation, a flip, a smoothing pass) with a description; the
// journal keeps the primitive edits it made (see EditLog), so undo restores the mesh exactly, handles
// included, and redo replays it exactly. Applying a new step after an undo drops the steps that were undone.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/all_or_nothing.h"

namespace hexdual {

class Journal {
 public:
  /// Runs `edit` on `mesh` all-or-nothing and records it as one step. Returns what `edit` returns.
  template <class Edit>
  auto apply(HexMesh& mesh, std::string description, Edit&& edit) -> decltype(edit()) {
    EditLog step;
    EditLog* outer = mesh.edit_log();
    mesh.set_edit_log(&step);
    struct Restore {
      HexMesh& mesh;
      EditLog* outer;
      ~Restore() { mesh.set_edit_log(outer); }
    } restore{mesh, outer};
    // Everything that can run out of memory comes before the edit or is undone with it, so that a failure
    // leaves the mesh and the journal as they were.
    steps_.reserve(done_ + 1);
    std::vector<Step> dropped;  // the undone steps this one drops, kept for take_back
    dropped.reserve(steps_.size() - done_);
    const HexTopology::Capacities before = mesh.topology().capacities();
    auto result = all_or_nothing(mesh, std::forward<Edit>(edit));
    if (outer != nullptr) {
      try {
        outer->append(step);
      } catch (...) {
        undo_edits(mesh, step);
        mesh.release_deleted_tail(before);  // as all_or_nothing does: the step's handles are given back
        throw;
      }
    }
    for (std::size_t i = done_; i < steps_.size(); ++i) dropped.push_back(std::move(steps_[i]));  // no allocation
    steps_.resize(done_);
    steps_.push_back({std::move(description), std::move(step), before});
    dropped_ = std::move(dropped);
    dropped_by_ = done_;
    ++done_;
    return result;
  }

  [[nodiscard]] bool can_undo() const { return done_ > 0; }
  [[nodiscard]] bool can_redo() const { return done_ < steps_.size(); }
  /// Undoes the newest applied step; throws std::logic_error when there is none.
  void undo(HexMesh& mesh);
  /// Redoes the oldest undone step; throws std::logic_error when there is none.
  void redo(HexMesh& mesh);
  /// Undoes the newest applied step and forgets it, so that it cannot be redone, and gives back the slots it
  /// took (the next entities get the handles they would have had without it): for a step its caller refuses
  /// after the fact. When it is the step applied last, the steps that had been undone before it (which it
  /// dropped) can be redone again, as if it had never been applied; returns how many. Throws
  /// std::logic_error when there is none.
  std::size_t take_back(HexMesh& mesh);

  [[nodiscard]] std::size_t num_applied() const { return done_; }
  [[nodiscard]] std::size_t num_steps() const { return steps_.size(); }
  [[nodiscard]] const std::string& description(std::size_t step) const { return steps_.at(step).description; }

 private:
  struct Step {
    std::string description;
    EditLog log;
    HexTopology::Capacities before;  // the slots before the step: take_back gives the step's back
  };
  std::vector<Step> steps_;
  std::size_t done_ = 0;
  std::vector<Step> dropped_;   // the undone steps the step at dropped_by_ dropped when it was applied
  std::size_t dropped_by_ = 0;
};

}  // namespace hexdual
