// Legacy VTK .vtk, ASCII and BINARY UNSTRUCTURED_GRID: hexes are cell type 12, and quad cells (type 9) with a
// label are labelled faces (boundary conditions); other cells are skipped and counted. Labels come from the
// first label-like point or cell array ("label", "material", "gmsh:physical", ...; written as "label").
// The file's node and element numbers are the arrays GlobalNodeId and GlobalElementId (ParaView's names for
// Exodus number maps): read as the numbers of the points and cells, and written when the mesh carries
// numbers (WriteOptions); without them points and cells are numbered by position from 0.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `text` (a whole file); `source` names it in errors. Throws ParseError.
[[nodiscard]] ReadResult read_vtk(std::string_view text, const std::string& source, const ReadOptions& options = {});
/// Writes `mesh`. Throws UnrepresentableError, before writing anything, for a state the format cannot hold.
void write_vtk(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
