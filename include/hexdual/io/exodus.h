// Exodus II (.exo .e .ex2 .g), the finite-element format of Sandia's SEACAS, Cubit and MOOSE, stored in
// netCDF (classic, 64-bit offset or netCDF-4/HDF5: whatever libnetcdf opens), read and written through
// libnetcdf.
//
// Reading: the nodes (coordx/coordy/coordz, or the old single coord), the element blocks whose type is HEX,
// HEX8 or HEXAHEDRON with 8 nodes (Exodus's corner order is VTK's), each hex labelled with its block's id
// (eb_prop1; the block's position 1..n when there is none or it is 0). Side sets become labelled quads
// (label: the set's id, ss_prop1, or its position), node sets vertex labels (ns_prop1 or position); a node in
// several node sets takes the label of the last one in the file, and a warning finding counts such nodes.
// Blocks of other types (TETRA4, SHELL4, HEX20, ...), side-set sides on them, time steps, results variables
// and distribution factors are skipped and counted in the report. Names (eb_names, ss_names, ns_names) are
// reported in ReadReport::named_labels with the label each became ("element block steel (hexes)": 7);
// QA and info records, attributes and number maps are ignored. Element numbers in side sets are Exodus's
// global ones: blocks in file order, the elements of each in order.
//
// Writing: one element block per hex label (its id the label; unlabelled hexes in a block whose id is the
// smallest positive integer no label uses), blocks in increasing id, so the hexes are in the file in block
// order, which differs from the mesh's order when labels interleave; one side set per quad label, one node
// set per vertex label (named block_<id>, surface_<id>, nodelist_<id>), 64-bit-offset netCDF with double
// coordinates. The file is written beside the target
// under a temporary name and renamed, so nothing is left half-written; a state vertex lists cannot hold is
// refused before any file is made.
//
// Bad input: the header of a classic, 64-bit-offset or CDF-5 file is checked by hexdual before libnetcdf
// parses it (libnetcdf 4.9.0 crashes or hangs on some malformed headers), and every variable is checked for
// rank, shape, type and size before it is read. A netCDF-4 file is parsed by HDF5, which cannot be checked
// beforehand: HDF5 1.10.8 can crash or hang on a malformed one (tests/io/data/exodus_libnetcdf_crashes/),
// so a caller that must survive damaged files reads them in a child process: read_mesh_isolated
// (read_mesh_isolated.h), as the CLI and the Python module do.
//
// libnetcdf keeps global state and is not thread-safe: calls into it here are serialised by one mutex.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `bytes` (a whole file); `source` names it in errors. Throws ParseError (line 0: binary data).
[[nodiscard]] ReadResult read_exodus(std::string_view bytes, const std::string& source,
                                     const ReadOptions& options = {});
/// Writes `mesh` to `path` (netCDF writes files, not streams). Throws UnrepresentableError, before any file
/// is made, for a state the format cannot hold, and std::runtime_error when the file cannot be written.
void write_exodus(const std::filesystem::path& path, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
