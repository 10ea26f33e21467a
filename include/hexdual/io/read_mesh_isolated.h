// Reading a file in a child process, for files whose parsing library is not safe with damaged input.
//
// HDF5 (under netCDF-4 files, such as Exodus II written by meshio or newer SEACAS tools) can crash or hang on
// a damaged file, and nothing can check such a file beforehand. read_mesh_isolated reads those in a forked
// child: the child runs read_mesh and hands back the mesh as OVM text (which holds every state) and the
// report as CBOR (byte for byte); a crash or a hang of the child becomes an exception in the caller, never a
// crash of its own. Other files are read in the process by read_mesh.
//
// Linux (fork, pipe, poll, prctl, close_range). The child runs nothing of the caller's but read_mesh and
// _exit, keeps no file of the caller's open, and dies with it. Reads from several threads are safe among
// themselves; a fork elsewhere in the caller while one runs may hold the pipe open and delay the answer.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Whether the file is a regular file in HDF5 (its signature at 0, 512, 1024 or 2048 bytes); a pipe is not
/// looked into.
[[nodiscard]] bool is_hdf5_file(const std::filesystem::path& path);

struct ChildReadOptions {
  /// How long the child may take before it is killed and the read fails.
  std::chrono::seconds timeout{60};
  /// Called about once a second while the child reads; an exception it throws kills the child and is
  /// rethrown (a way to stop the wait, e.g. on Ctrl-C).
  std::function<void()> waiting;
};

/// read_mesh(path, read) in a child process (read.progress is not called there). Throws ParseError and
/// std::bad_alloc as read_mesh does, std::runtime_error when the child crashed, took longer than the
/// timeout, or read_mesh threw anything else there.
[[nodiscard]] ReadResult read_mesh_in_child(const std::filesystem::path& path, const ReadOptions& read,
                                            const ChildReadOptions& child);

/// read_mesh, except that an HDF5 file is read by read_mesh_in_child, given a minute and 5 s per MB;
/// meanwhile options.progress is called with 0 about once a second (so it can throw to stop the wait),
/// and with 1 at the end.
[[nodiscard]] ReadResult read_mesh_isolated(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace hexdual
