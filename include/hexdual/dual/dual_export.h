// Export of the dual for ParaView: the mesh with its sheets per hex, the sheets as surfaces and the chords
// as curves, as three ASCII VTU (VTK XML UnstructuredGrid) files that meshio also reads.
//
// For a prefix OUT (a trailing ".vtu" is dropped):
//   OUT.vtu         the hexes (VTK_HEXAHEDRON) with cell data label, sheet_0, sheet_1, sheet_2: the ids of the
//                   sheets crossing the hex in its local directions x (corners 0-1), y (1-2), z (0-4)
//   OUT_sheets.vtu  the sheet surfaces: in each hex, per direction, the VTK_QUAD through the midpoints of the
//                   hex's 4 edges of that direction (points shared by edge), with cell data sheet, hex, direction
//   OUT_chords.vtu  the chords: per chord the path quad centre, hex centre, quad centre, ... (back to the first
//                   quad for a closed chord) as VTK_LINE segments (meshio 5 does not read VTK_POLY_LINE), with
//                   cell data chord, step (position along the chord) and closed (0 or 1)
// Sheet and chord ids are those of HexDual; -1 where a hex has no sheet in a direction.
#pragma once

#include <filesystem>
#include <iosfwd>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

struct DualExportPaths {
  std::filesystem::path mesh;    ///< OUT.vtu
  std::filesystem::path sheets;  ///< OUT_sheets.vtu
  std::filesystem::path chords;  ///< OUT_chords.vtu
};

/// The three file names for a prefix (a trailing ".vtu" is dropped).
[[nodiscard]] DualExportPaths dual_export_paths(const std::filesystem::path& prefix);

/// Writes the three files; throws std::runtime_error naming the file when one cannot be written, and
/// std::invalid_argument, writing nothing, when the dual is not the mesh's as it is (require_dual_of).
DualExportPaths write_dual_vtu(const std::filesystem::path& prefix, const HexMesh& mesh, const HexDual& dual);

void write_dual_mesh_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual);
void write_sheet_surfaces_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual);
void write_chord_curves_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual);

}  // namespace hexdual
