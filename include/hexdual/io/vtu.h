// VTU (VTK XML UnstructuredGrid) writer for ParaView: points, hexes (type 12), labelled faces as quad cells
// (type 9) after the hexes, the vertex, hex and face labels as point and cell data "label", and the file's
// numbers, when the mesh carries them (WriteOptions), as GlobalNodeId and GlobalElementId. Write only.
#pragma once

#include <iosfwd>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Writes `mesh` as ASCII VTU. Throws UnrepresentableError for a state vertex lists cannot hold.
void write_vtu(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
