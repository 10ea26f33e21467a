// EditLog: the primitive edits made to a HexMesh, in order, each with what it takes to undo it.
//
// A HexMesh with an attached log records every add, delete, quad replacement, move and relabel. undo_edits
// replays the inverses in reverse order, reviving deleted entities under their old handles, so the mesh
// comes back exactly (handles included); redo_edits replays the log forward again. Operations use it to be
// all-or-nothing even if something fails half-way, and the journal uses it for undo and redo.
// An edit that remakes the whole mesh (uniform refinement) is one record, replace_mesh, which keeps the
// state it replaced; undoing it swaps that state back in (and keeps the replacement for a redo), so neither
// direction allocates. Such a record ties the log to its mesh: a copy of the log copies the state.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/make_room.h"

namespace hexdual {

struct Edit {
  enum class Kind : std::uint8_t {
    add_vertex, add_edge, add_quad, add_hex,
    delete_vertex, delete_edge, delete_quad, delete_hex,
    replace_hex_quad, set_position, set_vertex_label, set_hex_label, set_quad_label,
    succeed_quad,  ///< a record only: new_quad takes the place of old_quad (for its label); changes nothing
    labels_carried,  ///< a record only: carry_quad_labels read the records before it; changes nothing
    replace_mesh   ///< the whole mesh replaced; index: the log's state it swaps with (the n-th replacement)
  };
  Kind kind{};
  std::uint32_t index = 0;                 ///< the entity's handle index
  std::array<std::uint32_t, 8> vertices{};  ///< edge: 2, quad: 4, hex: 8 vertex indices
  std::array<std::uint32_t, 6> below{};     ///< quad: its 4 edges; hex: its 6 quads
  int face = 0;                             ///< replace_hex_quad: the local face
  std::uint32_t old_quad = 0, new_quad = 0;  ///< replace_hex_quad, succeed_quad
  Vec3 old_position = Vec3::Zero(), new_position = Vec3::Zero();
  int old_label = 0, new_label = 0;
};

class EditLog {
 public:
  EditLog() = default;
  /// A copy has its own copy of the states its replace_mesh records swap with (see append), and is no
  /// run's log (mark_as_run).
  EditLog(const EditLog& other);
  EditLog& operator=(const EditLog& other);
  EditLog(EditLog&&) noexcept = default;
  EditLog& operator=(EditLog&&) noexcept = default;
  ~EditLog() = default;

  /// Lets the next record() go through without allocating: the mesh calls it before it changes anything,
  /// so that an edit is never made and then left out of the log for want of memory.
  void make_room_for_one() { make_room(edits_, 1); }
  /// The same for the next n records (a caller about to make n edits that must not stop half-way).
  void make_room_for(std::size_t n) { make_room(edits_, n); }
  /// The same for the next record_replacement() (which also needs a state to keep).
  void make_room_for_replacement();
  void record(const Edit& edit) { edits_.push_back(edit); }
  /// Records that the whole mesh was replaced, taking `replaced` (the state before) into the record;
  /// allocates nothing after make_room_for_replacement (HexMesh::replace_with).
  void record_replacement(HexMesh& replaced) noexcept;
  /// Appends other's records. The two logs then share the states of other's replace_mesh records: they
  /// are logs of one mesh (a run's and its journal's), and undoing through either moves the state.
  void append(const EditLog& other);
  void clear();
  /// Drops the records after the first n (allocates nothing).
  void truncate(std::size_t n);
  [[nodiscard]] bool empty() const { return edits_.empty(); }
  [[nodiscard]] const std::vector<Edit>& edits() const { return edits_; }
  /// Whether some record replaces the whole mesh (handles before it name entities of another state).
  [[nodiscard]] bool replaces_mesh() const { return !states_.empty(); }
  /// The records after the last replace_mesh (all of them when there is none): those that name entities of
  /// the mesh as it is now.
  [[nodiscard]] std::span<const Edit> edits_since_replacement() const;
  /// Throws std::logic_error unless every replace_mesh record is applied (forward = false: the log can be
  /// undone) or every one is undone (forward = true: it can be redone). undo_edits and redo_edits check it
  /// before they change anything: a replacement undone twice would otherwise swap the wrong state in.
  void check_replacements(bool forward) const;
  /// Undoes (forward = false) or redoes a replace_mesh record on `mesh`: swaps the mesh with the state the
  /// record keeps (allocates nothing). The states are what undo and redo move between the log and the mesh,
  /// so this changes them even though the log is const.
  void swap_replaced_state(HexMesh& mesh, const Edit& replacement, bool forward) const;
  /// Marks the log of one all_or_nothing run, so that a run nested in it (an operation inside a flip)
  /// knows it is part of a larger one. `enclosing` is the log of the run this one is nested in, if any;
  /// `in_steps`: the runs nested in this one carry their labels as steps of their own
  /// (all_or_nothing_in_steps).
  void mark_as_run(const EditLog* enclosing = nullptr, bool in_steps = false) {
    run_ = true;
    enclosing_run_ = enclosing;
    in_steps_ = in_steps;
  }
  [[nodiscard]] bool is_run() const { return run_; }
  [[nodiscard]] bool runs_in_steps() const { return in_steps_; }
  /// The log of the run this run is nested in (null for an outermost run). While this run goes on, that
  /// log holds what the enclosing run did before it: carry_quad_labels reads back through them.
  [[nodiscard]] const EditLog* enclosing_run() const { return enclosing_run_; }

 private:
  // What a replace_mesh record swaps with the mesh: the state before it while the record is applied, the
  // state after it while it is undone.
  struct ReplacedState {
    HexMesh other;
    bool applied = true;
  };
  std::vector<Edit> edits_;
  std::vector<std::shared_ptr<ReplacedState>> states_;  // by replace_mesh record, in their order
  std::shared_ptr<ReplacedState> pending_;              // made by make_room_for_replacement
  bool run_ = false;
  bool in_steps_ = false;
  const EditLog* enclosing_run_ = nullptr;
};

/// Undoes the log's edits, newest first. The mesh must be in the state the log left it in.
void undo_edits(HexMesh& mesh, const EditLog& log);
/// Replays the log's edits, oldest first, on the state undo_edits left.
void redo_edits(HexMesh& mesh, const EditLog& log);

}  // namespace hexdual
