// Journal: a history of edits of one mesh that can be undone and redone, step by step.
//
// Each step is any all-or-nothing edit (an operation, a flip, a smoothing pass) with a description; the
// journal keeps the primitive edits it made (see EditLog), so undo restores the mesh exactly, handles
// included, and redo replays it exactly. Applying a new step after an undo drops the steps that were undone.
//
// The mesh must be edited only through the journal while it holds steps: undo replays the steps' records
// backwards, which an edit in between would contradict. The journal notices an edit outside it that
// created or deleted entities (the slots or counts differ from those its last action left): undo, redo and
// take_back then throw std::logic_error, changing nothing, and apply drops the older steps (they can no
// longer be undone) before it records the new one. Moving vertices or relabelling outside is not noticed and
// is harmless: undo restores what the steps changed. Compacting the mesh inside a step is refused (see
// HexMesh::compact).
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
    const bool edited_outside = !left_as_last_action(mesh);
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
    if (edited_outside) {  // the older steps' records no longer fit the mesh: drop them, none to restore
      steps_.clear();
      done_ = 0;
    }
    for (std::size_t i = done_; i < steps_.size(); ++i) dropped.push_back(std::move(steps_[i]));  // no allocation
    steps_.resize(done_);
    steps_.push_back({std::move(description), std::move(step), before});
    dropped_ = std::move(dropped);
    dropped_by_ = done_;
    ++done_;
    last_shape_ = shape_of(mesh);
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
  // What an edit that creates or deletes entities changes: the slots and the live counts.
  struct Shape {
    HexTopology::Capacities slots;
    std::size_t vertices = 0, edges = 0, quads = 0, hexes = 0;
    friend bool operator==(const Shape&, const Shape&) = default;
  };
  [[nodiscard]] static Shape shape_of(const HexMesh& mesh) {
    const HexTopology& t = mesh.topology();
    return {t.capacities(), t.num_vertices(), t.num_edges(), t.num_quads(), t.num_hexes()};
  }
  /// Whether the mesh is as the journal's last action left it (true before the first).
  [[nodiscard]] bool left_as_last_action(const HexMesh& mesh) const { return steps_.empty() || shape_of(mesh) == last_shape_; }
  void require_left_as_last_action(const HexMesh& mesh, const char* what) const;

  struct Step {
    std::string description;
    EditLog log;
    HexTopology::Capacities before;  // the slots before the step: take_back gives the step's back
  };
  std::vector<Step> steps_;
  std::size_t done_ = 0;
  std::vector<Step> dropped_;   // the undone steps the step at dropped_by_ dropped when it was applied
  std::size_t dropped_by_ = 0;
  Shape last_shape_;  // the mesh as the last apply, undo, redo or take_back left it
};

}  // namespace hexdual
