// The meeting point of the vertex-list formats (MEDIT, VTK, VTU, Gmsh, Abaqus) and HexMesh, internal to src/io.
//
// Readers fill a HexMeshSource and finish through build_read_result; writers take a HexMeshSource made by
// export_vertex_lists, which renumbers the live vertices densely and refuses states vertex lists cannot hold.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual::detail {

/// The live vertices and hexes of `mesh` as dense lists; throws UnrepresentableError naming the problems
/// and `format_name` when representable_as_vertex_lists finds any. The lists' point_numbers and
/// hex_numbers are what the formats with numbers of their own write: options' numbers where they hold
/// (see WriteOptions), else 1, 2, ...
[[nodiscard]] HexMeshSource export_vertex_lists(const HexMesh& mesh, std::string_view format_name,
                                                const WriteOptions& options = {});

/// Formats where every element belongs to a labelled group (Exodus blocks, Gmsh once any physical group
/// exists) put the hexes of label 0 into the group of the smallest positive label no hex has; they read
/// back with that label. `hexes_by_label` is keyed by label; returns the label, or 0 when no hex has label 0.
/// Warns through `options`, saying `why`, when it is not 0.
template <class ByLabel>
int move_unlabelled_hexes(ByLabel& hexes_by_label, const WriteOptions& options, std::string_view why) {
  const auto unlabelled = hexes_by_label.find(0);
  if (unlabelled == hexes_by_label.end() || unlabelled->second.empty()) return 0;
  auto hexes = std::move(unlabelled->second);
  hexes_by_label.erase(unlabelled);
  int fresh = 1;
  while (hexes_by_label.contains(fresh)) ++fresh;
  if (options.warning)
    options.warning(fmt::format("the hexes without a label ({}) are written with label {} ({}); they read back with it",
                                hexes.size(), fresh, why));
  hexes_by_label[fresh] = std::move(hexes);
  return fresh;
}

/// What VTK files write as GlobalNodeId and GlobalElementId (the names ParaView's Exodus reader gives the
/// number maps): the points' numbers, and the cells' (the hexes', then the labelled faces' after the
/// largest). Empty when `lists` carries no numbers (none were given) or the faces' would not fit.
inline constexpr std::string_view node_numbers_name = "GlobalNodeId";
inline constexpr std::string_view element_numbers_name = "GlobalElementId";
[[nodiscard]] std::vector<std::uint64_t> point_numbers_to_write(const HexMeshSource& lists);
[[nodiscard]] std::vector<std::uint64_t> cell_numbers_to_write(const HexMeshSource& lists);

/// The narrowest of the signed types VTK files store numbers in that holds all of `numbers`; none above
/// 2^63 - 1 (VTK's ids are signed: such numbers are not written).
enum class IntegerType { int32, int64, none };
[[nodiscard]] inline IntegerType integer_type_for(const std::vector<std::uint64_t>& numbers) {
  const std::uint64_t largest = numbers.empty() ? 0 : *std::max_element(numbers.begin(), numbers.end());
  if (largest <= static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) return IntegerType::int32;
  if (largest <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return IntegerType::int64;
  return IntegerType::none;
}

/// Builds the mesh from what a reader parsed (its points are moved); corner indices must already be checked.
/// Throws ParseError naming `file` when the file has points but no hexahedron (a mesh of other cells is no
/// hex mesh: what was read past is named; a file with neither is an empty mesh) or a point that is not finite (Exodus stores raw doubles,
/// an Abaqus instance's placement can overflow).
[[nodiscard]] ReadResult build_read_result(HexMeshSource&& source, ReadReport report, const std::string& file);

void write_medit_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options);
void write_vtk_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options);
void write_vtu_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options);
void write_gmsh_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options);
void write_abaqus_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options);
/// Writes an Exodus II file at `path` (netCDF writes files, not streams); `target_name` names it in errors.
void write_exodus_lists(const std::filesystem::path& path, const std::filesystem::path& target_name,
                        const HexMeshSource& lists, const WriteOptions& options);

/// Writes and clears the buffer once it has grown past `threshold` bytes (0: always).
inline void flush_buffer(std::ostream& out, fmt::memory_buffer& buffer, std::size_t threshold = 0) {
  if (buffer.size() < threshold) return;
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  buffer.clear();
}

/// Reports progress over `done` of `total` items every 1%.
class WriteProgress {
 public:
  WriteProgress(const WriteOptions& options, std::size_t total) : options_(options), step_(std::max<std::size_t>(total / 100, 1)), total_(total) {}
  void item(std::size_t done) const {
    if (options_.progress && done % step_ == 0) options_.progress(static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(total_, 1)));
  }
  void finish() const {
    if (options_.progress) options_.progress(1.0);
  }

 private:
  const WriteOptions& options_;
  std::size_t step_;
  std::size_t total_;
};

inline constexpr std::size_t flush_threshold = 1 << 16;

}  // namespace hexdual::detail
