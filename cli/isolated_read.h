// Reading a file in a child process, for files whose parsing library is not safe with damaged input.
//
// HDF5 (under netCDF-4 files, such as Exodus II written by meshio or newer SEACAS tools) can crash or hang on
// a damaged file, and nothing can check such a file beforehand. The CLI reads those in a forked child: the
// child runs read_mesh and hands back the mesh as OVM text (which holds every state) and the report as
// JSON; a crash or a hang of the child becomes a clear error of the CLI, never a crash of its own.
#pragma once

#include <chrono>
#include <filesystem>

#include "hexdual/io/mesh_io.h"

namespace hexdual::cli {

/// Whether the file is an HDF5 file (its signature at 0, 512, 1024 or 2048 bytes).
[[nodiscard]] bool is_hdf5_file(const std::filesystem::path& path);

/// read_mesh in a child process. Throws ParseError as read_mesh does, std::runtime_error when the child
/// crashed or took longer than `timeout`, std::bad_alloc when it ran out of memory.
[[nodiscard]] ReadResult read_mesh_in_child(const std::filesystem::path& path, std::chrono::seconds timeout);

}  // namespace hexdual::cli
