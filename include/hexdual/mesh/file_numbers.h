// FileNumbers: how an input file numbers its points or its elements.
//
// A file names its entities its own way: Abaqus by node and element numbers, Gmsh by tags, MEDIT by position
// from 1, VTK by position from 0 among all its cells. hexdual's handles are positions from 0 among what was
// built, so "hex 8" of a finding may be element 1017 of the file. A FileNumbers maps an entity's position
// back to the file's number and noun, so that a report can say both. Edits that replace a hex by a changed
// copy (face shrink, open-collapse) hand its number on to the copy (carry_numbers_to_successors).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual {

struct FileNumbers {
  /// In `numbers`: the entity has no number here (it was made since the file was read). Readers refuse a
  /// file that gives this number.
  static constexpr std::uint64_t none = std::numeric_limits<std::uint64_t>::max();

  std::string noun;                    ///< what the file calls one: "node", "element", "hexahedron", "cell"...
  std::uint64_t first = 0;             ///< the number of entity 0 when `numbers` is empty
  std::vector<std::uint64_t> numbers;  ///< empty (numbered first, first + 1, ...), or one per entity
  /// With `numbers` empty: how many entities, from position 0, have a number. A mesh's numbers (ReadReport)
  /// cover what the file had, not the entities made since; a file's (HexMeshSource) leave it unbounded.
  std::size_t count = std::numeric_limits<std::size_t>::max();
  /// The largest number of an entity the numbers no longer list (left out by the build, or deleted and then
  /// compacted away), 0 for none: a writer numbers new entities after it too, so that a number the file
  /// gave never names another entity.
  std::uint64_t retired = 0;

  [[nodiscard]] std::uint64_t number(std::size_t i) const { return numbers.empty() ? first + i : numbers[i]; }
  /// "element 1017".
  [[nodiscard]] std::string name(std::size_t i) const { return noun + " " + std::to_string(number(i)); }
  /// Whether entity i has a number here: it had one in the file, or is the successor of one that had.
  [[nodiscard]] bool covers(std::size_t i) const {
    return !noun.empty() && (numbers.empty() ? i < count : i < numbers.size() && numbers[i] != none);
  }
};

/// Hands each replaced hex's number on to its successor ((deleted, created) pairs, as
/// TopologyChange::replaced_hexes gives them), so that an element keeps its number through a face shrink or
/// an open-collapse. A successor of a hex the numbers do not cover stays uncovered. Numbers without a list
/// get one, up to the last successor; the positions past their count get none.
void carry_numbers_to_successors(FileNumbers& numbers, std::span<const std::pair<HexHandle, HexHandle>> replaced);

/// The numbers of `count` entities, without the list when they run on by one from the first (Gmsh tags
/// 1..n, VTK hexes that come before the other cells), so that they read as what they are and take no memory.
[[nodiscard]] FileNumbers without_a_list_if_consecutive(FileNumbers numbers, std::size_t count);

/// The numbers of the entities kept when those at the sorted positions `left_out` are dropped; the largest
/// dropped one is retired.
[[nodiscard]] FileNumbers without(const FileNumbers& numbers, std::size_t count, const std::vector<std::size_t>& left_out);

}  // namespace hexdual
