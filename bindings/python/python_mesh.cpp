#include "python_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace hexdual::python {

PythonMesh::PythonMesh(HexMesh mesh, ReadReport source)
    : mesh_(std::move(mesh)),
      source_(std::move(source)),
      source_findings_(source_.findings),
      hex_numbers_(source_.hex_numbers) {}

PythonMesh::PythonMesh(const PythonMesh& other)
    : mesh_(other.mesh_),
      source_(other.source_),
      source_findings_(other.source_findings_),
      hex_numbers_(other.hex_numbers_) {}

PythonMesh::Busy::Busy(const PythonMesh& mesh, const char* what) : mesh_(mesh) {
  if (mesh.busy_)
    throw std::runtime_error(std::string(what) + ": the mesh is being edited or searched (a progress callback may not "
                             "change it)");
  mesh.busy_ = true;
}

void PythonMesh::record_step(std::vector<std::pair<HexHandle, HexHandle>> replaced) {
  // The undone steps the journal dropped, kept as it keeps them, for take_back (edit() made the room).
  for (std::size_t i = journal_.num_applied() - 1; i < steps_.size(); ++i)
    pending_dropped_.push_back(std::move(steps_[i]));
  std::swap(dropped_steps_, pending_dropped_);
  pending_dropped_.clear();
  steps_.resize(journal_.num_applied() - 1);
  NumberStep step;
  step.replaced = std::move(replaced);
  carry(step);
  steps_.push_back(std::move(step));
  source_findings_.clear();
  ++version_;
}

void PythonMesh::carry(NumberStep& step) {
  step.size_before = hex_numbers_.numbers.size();
  step.overwritten.clear();
  for (const auto& pair : step.replaced) {
    const std::uint32_t slot = pair.second.index();
    if (slot < step.size_before) step.overwritten.emplace_back(slot, hex_numbers_.numbers[slot]);
  }
  carry_numbers_to_successors(hex_numbers_, step.replaced);
}

void PythonMesh::undo() {
  const Busy busy(*this, "undo");
  if (!journal_.can_undo()) throw std::out_of_range("nothing to undo");
  journal_.undo(mesh_);
  uncarry(steps_[journal_.num_applied()]);
  ++version_;
}

void PythonMesh::take_back() {
  const Busy busy(*this, "take back");
  steps_.reserve(journal_.num_applied() + dropped_steps_.size());
  const std::size_t restored = journal_.take_back(mesh_);
  uncarry(steps_[journal_.num_applied()]);
  steps_.resize(journal_.num_applied());
  if (restored != 0)  // the journal can redo the steps the taken-back one had dropped: so can the numbers
    for (NumberStep& step : dropped_steps_) steps_.push_back(std::move(step));
  dropped_steps_.clear();
  ++version_;
}

void PythonMesh::uncarry(const NumberStep& step) {
  for (auto it = step.overwritten.rbegin(); it != step.overwritten.rend(); ++it)
    hex_numbers_.numbers[it->first] = it->second;
  hex_numbers_.numbers.resize(step.size_before);
}

void PythonMesh::redo() {
  const Busy busy(*this, "redo");
  if (!journal_.can_redo()) throw std::out_of_range("nothing to redo");
  journal_.redo(mesh_);
  carry(steps_[journal_.num_applied() - 1]);
  ++version_;
}

std::vector<std::string> PythonMesh::history() const {
  std::vector<std::string> steps;
  for (std::size_t i = 0; i < journal_.num_applied(); ++i) steps.push_back(journal_.description(i));
  return steps;
}

CompactionMap PythonMesh::compact() {
  const Busy busy(*this, "compact");
  CompactionMap map = mesh_.compact();
  journal_ = Journal();
  steps_.clear();
  dropped_steps_.clear();
  source_findings_.clear();
  // The file's numbers follow their entities to the new handles.
  const auto renumber = [](FileNumbers& numbers, const auto& to_new, std::size_t live) {
    if (numbers.noun.empty()) return;
    std::vector<std::uint64_t> kept(live, FileNumbers::none);
    for (std::size_t old = 0; old < to_new.size(); ++old) {
      if (!numbers.covers(old)) continue;
      if (to_new[old].is_valid()) kept[to_new[old].index()] = numbers.number(old);
      else numbers.retired = std::max(numbers.retired, numbers.number(old));  // never given again
    }
    numbers.numbers = std::move(kept);
  };
  renumber(hex_numbers_, map.hexes, mesh_.topology().num_hexes());
  renumber(source_.vertex_numbers, map.vertices, mesh_.topology().num_vertices());
  ++version_;
  ++numbering_;
  return map;
}

namespace {

std::optional<std::uint64_t> number_in(const FileNumbers& numbers, std::uint32_t index) {
  if (!numbers.covers(index)) return std::nullopt;
  return numbers.number(index);
}

}  // namespace

std::optional<std::uint64_t> PythonMesh::vertex_file_number(VertexHandle v) const {
  return number_in(source_.vertex_numbers, v.index());
}

std::optional<std::uint64_t> PythonMesh::hex_file_number(HexHandle h) const {
  return number_in(hex_numbers_, h.index());
}

WriteOptions PythonMesh::write_options() const {
  WriteOptions options;
  if (source_.vertex_numbers_are_ids) options.vertex_numbers = source_.vertex_numbers;
  if (source_.hex_numbers_are_ids) options.hex_numbers = hex_numbers_;
  options.label_names = source_.label_names;
  options.hex_element_type = source_.hex_element_type;
  return options;
}

}  // namespace hexdual::python
