// PythonMesh: what a hexdual.Mesh is on the C++ side. The mesh, the journal of its edits (so that Python can
// undo and redo them), and what writing it back needs from the file it was read from: label names, the
// element type and the file's numbers, the hex numbers carried through edits as the CLI carries them.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/journal.h"
#include "initialised_caster.h"

namespace hexdual::python {

namespace py = pybind11;

/// The (deleted, created) hex pairs of an edit's result, for carrying file numbers; none for an edit that
/// replaces no hex (smoothing). Other results add an overload beside their type (found by ADL).
inline std::vector<std::pair<HexHandle, HexHandle>> replaced_hexes_of(const TopologyChange& change) {
  return change.replaced_hexes;
}
inline std::vector<std::pair<HexHandle, HexHandle>> replaced_hexes_of(const FlipResult& flip) {
  return flip.change.replaced_hexes;
}
template <class Other>
std::vector<std::pair<HexHandle, HexHandle>> replaced_hexes_of(const Other&) {
  return {};
}

class PythonMesh {
 public:
  PythonMesh() = default;
  explicit PythonMesh(HexMesh mesh) : mesh_(std::move(mesh)) {}
  PythonMesh(HexMesh mesh, ReadReport source);
  /// A copy of the mesh and of what it came from, with an empty history.
  PythonMesh(const PythonMesh& other);
  PythonMesh& operator=(const PythonMesh&) = delete;

  [[nodiscard]] const HexMesh& mesh() const { return mesh_; }
  [[nodiscard]] const ReadReport& source() const { return source_; }
  /// Findings of the read or build that made this mesh; dropped at its first edit (their handles may go).
  [[nodiscard]] const std::vector<Finding>& source_findings() const { return source_findings_; }
  /// Counts every change of the mesh (edits, undo, redo): a Dual built at one count is stale at another.
  [[nodiscard]] std::uint64_t version() const { return version_; }
  /// How many times compact() renumbered the ids: a Change names hexes of one numbering.
  [[nodiscard]] std::uint64_t numbering() const { return numbering_; }

  /// Runs `edit(mesh)` all-or-nothing as one step of the history; returns what it returns. Refused (as
  /// every change below) while another edit of this mesh runs, e.g. from its progress callback.
  template <class Edit>
  auto edit(const std::string& description, Edit&& edit) -> decltype(edit(std::declval<HexMesh&>())) {
    const Busy busy(*this, "edit");
    steps_.reserve(journal_.num_applied() + 1);
    pending_dropped_.clear();  // record_step fills it without allocating
    pending_dropped_.reserve(steps_.size() - journal_.num_applied());
    auto result = journal_.apply(mesh_, description, [&] { return edit(mesh_); });
    record_step(replaced_hexes_of(result));
    return result;
  }

  [[nodiscard]] bool can_undo() const { return journal_.can_undo(); }
  [[nodiscard]] bool can_redo() const { return journal_.can_redo(); }
  void undo();
  void redo();
  /// Undoes the newest step and forgets it: for a step refused after it ran (a warning raised as an error).
  /// The steps it had dropped from the redo history can be redone again.
  void take_back();

  /// Marks the mesh as in use for the scope: work that reads it while calling back into Python (a search
  /// from it) holds one, so that the callback cannot change it underneath. Throws std::runtime_error when
  /// the mesh is already in use.
  class Busy {
   public:
    Busy(const PythonMesh& mesh, const char* what);
    ~Busy() { mesh_.busy_ = false; }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

   private:
    const PythonMesh& mesh_;
  };
  /// Descriptions of the applied steps, oldest first.
  [[nodiscard]] std::vector<std::string> history() const;

  /// Renumbers densely; the history is dropped (its handles would no longer mean anything).
  CompactionMap compact();

  /// The file's numbers of the vertices and hexes (a hex's carried to the hex an edit replaced it by): what
  /// "hex#1017" names. Empty nouns for a mesh made in Python.
  [[nodiscard]] const FileNumbers& vertex_numbers() const { return source_.vertex_numbers; }
  [[nodiscard]] const FileNumbers& hex_numbers() const { return hex_numbers_; }

  /// The file's number of a vertex or hex, if the file gave it one (a hex made since has none, unless it
  /// replaced a numbered hex).
  [[nodiscard]] std::optional<std::uint64_t> vertex_file_number(VertexHandle v) const;
  [[nodiscard]] std::optional<std::uint64_t> hex_file_number(HexHandle h) const;

  /// Options that write the mesh as the file it came from named and numbered it.
  [[nodiscard]] WriteOptions write_options() const;

 private:
  // How one step changed the carried hex numbers, to take it back: their list's length before and the
  // entries it overwrote.
  struct NumberStep {
    std::vector<std::pair<HexHandle, HexHandle>> replaced;
    std::size_t size_before = 0;
    std::vector<std::pair<std::uint32_t, std::uint64_t>> overwritten;
  };

  void record_step(std::vector<std::pair<HexHandle, HexHandle>> replaced);
  void carry(NumberStep& step);
  void uncarry(const NumberStep& step);

  HexMesh mesh_;
  Journal journal_;
  ReadReport source_;
  std::vector<Finding> source_findings_;
  FileNumbers hex_numbers_;        // the file's, carried to successors (empty noun: none)
  std::vector<NumberStep> steps_;  // one per journal step
  std::vector<NumberStep> dropped_steps_;  // those of the undone steps the newest step dropped
  std::vector<NumberStep> pending_dropped_;  // room for the next step's
  std::uint64_t version_ = 0;
  std::uint64_t numbering_ = 0;
  mutable bool busy_ = false;
};

}  // namespace hexdual::python

HEXDUAL_REFUSE_UNINITIALISED(hexdual::python::PythonMesh)
