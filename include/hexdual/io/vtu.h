// VTU (VTK XML UnstructuredGrid) writer for ParaView: points, hexes (type 12), and the vertex and hex
// labels as point and cell data. Write only.
#pragma once

#include <iosfwd>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Writes `mesh` as ASCII VTU. Throws UnrepresentableError for a state vertex lists cannot hold.
void write_vtu(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
