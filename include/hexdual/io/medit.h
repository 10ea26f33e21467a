// MEDIT .mesh (ASCII): Vertices, Hexahedra with refs (several Hexahedra sections, as meshio writes one per
// cell block, are read in order); Quadrilaterals, the other element sections, MEDIT's geometry links
// (VertexOnGeometricVertex, ... in the singular forms; libMeshb's plural VerticesOnGeometricEdges, ... are
// not known), Identifier and Geometry are read past and reported as skipped. Another keyword is refused:
// the size of its entries is unknown, so the rest of the file could not be read reliably.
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
