// MEDIT .mesh (ASCII): Vertices, Hexahedra with refs (several Hexahedra sections, as meshio writes one per
// cell block, are read in order); Quadrilaterals with refs, whose refs label the boundary quads on their
// vertices (boundary conditions; written back the same way). The other element sections, the geometry
// links (MEDIT's VertexOnGeometricVertex, ... and libMeshb's VerticesOnGeometricEdges, ..., whose entry
// size is taken from the first entry's line), Identifier and Geometry are read past and reported as
// skipped. Another keyword is refused: the size of its entries is unknown, so the rest of the file could not
// be read reliably.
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
