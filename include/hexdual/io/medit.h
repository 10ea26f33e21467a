// MEDIT .mesh (ASCII): Vertices, Hexahedra with refs; Quadrilaterals and other sections are read past and reported as skipped.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `text` (a whole file); `source` names it in errors. Throws ParseError.
[[nodiscard]] ReadResult read_medit(std::string_view text, const std::string& source, const ReadOptions& options = {});
/// Writes `mesh`. Throws UnrepresentableError, before writing anything, for a state the format cannot hold.
void write_medit(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
