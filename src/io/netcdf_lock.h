// netcdf_lock: the one lock around libnetcdf, internal to src/io.
//
// libnetcdf (and HDF5 below it) keeps a global table of open files and is not thread-safe: every call into
// it holds this lock (exodus.cpp), and read_mesh_in_child forks while holding it, so that no child starts
// with the library's state half-changed by another thread. It is the one piece of process-wide state in the
// library, forced by libnetcdf.
#pragma once

#include <mutex>

namespace hexdual::detail {

std::mutex& netcdf_lock();

}  // namespace hexdual::detail
