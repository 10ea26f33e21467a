// Gmsh .msh 4.1 ASCII: hexahedra (element type 5) with their physical tags as labels, also in partitioned
// files ($PartitionedEntities); quads (type 3) on a surface in a physical group as labelled faces (boundary
// conditions); vertex labels as the $NodeData view "label"; other elements and node-data views are skipped
// and counted. Node and element tags are the file's numbers (ReadReport) and are written back when given.
// $PhysicalNames name the labels of the volumes and surfaces they name (ReadReport::label_names), read as
// Gmsh reads them (the text between the first two double quotes), and are written from
// WriteOptions::label_names; a name Gmsh cannot hold (a double quote, a line end, over 127 characters) and
// the names of vertex labels are left out with a WriteOptions::warning.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `text` (a whole file); `source` names it in errors. Throws ParseError.
[[nodiscard]] ReadResult read_gmsh(std::string_view text, const std::string& source, const ReadOptions& options = {});
/// Writes `mesh`. Throws UnrepresentableError, before writing anything, for a state the format cannot hold.
void write_gmsh(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
