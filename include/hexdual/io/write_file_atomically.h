// Writing a file so that whoever reads it sees the old file or the whole new one, never a part.
//
// The content goes into a fresh file beside the target, which is then renamed onto it. On any failure the
// fresh file is removed and the target is as it was. A symbolic link is followed: the file it points to is
// replaced and the link stays. A file that exists keeps its permission bits.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace hexdual {

/// Runs `write(temporary)`, which makes the file `temporary` itself (for writers such as netCDF that write
/// files, not streams), then renames it onto `path`. Throws std::runtime_error naming `path` on an I/O
/// error, and lets what `write` throws through; either way nothing is left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

/// The same for a writer that fills a stream; a stream that fails (a full disk) is an error.
void write_stream_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write);

}  // namespace hexdual
