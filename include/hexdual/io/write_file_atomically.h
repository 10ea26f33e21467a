// Writing a file so that whoever reads it sees the old file or the whole new one, never a part.
//
// The content goes into a fresh file beside the target, which is then renamed onto it. On any failure the
// fresh file is removed and the target is as it was. A symbolic link is followed: the file it points to is
// replaced and the link stays. A file that exists keeps its permission bits; one that is read-only to the
// process is refused, as the shell's `>` would refuse it. The finished file is copied into the target
// instead of renamed onto it where a rename would change what the target is or is not allowed: another
// owner's file, a file with other hard links, a sticky or bind-mounted one, and a file in a folder that
// takes no new file (its temporary goes in the system's temporary folder). A device, pipe or terminal
// (/dev/null, a FIFO, /dev/stdout on a pipe) is written where it is. A file descriptor's name that leads to
// a regular file (/dev/stdout redirected to a file) is refused: give the file itself.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <span>

namespace hexdual {

/// Runs `write(temporary)`, which makes the file `temporary` itself (for writers such as netCDF that write
/// files, not streams), then renames it onto `path`. Throws FileError (io/file_error.h) naming `path` on an I/O
/// error, and lets what `write` throws through; either way nothing is left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

/// The same for a writer that fills a stream; a stream that fails (a full disk) is an error.
void write_stream_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write);

/// One file of a set that is written together.
struct StreamToWrite {
  std::filesystem::path path;
  std::function<void(std::ostream& out)> write;
};

/// Writes a set of files (a mesh and its companions) so that they appear together or not at all: every
/// file is written under its temporary name first, and only when all are complete are they renamed. A
/// failed write leaves none of them; only a failed rename or copy-in (see above), after the data is safely
/// written, can leave the files put in place before it.
void write_streams_atomically(std::span<const StreamToWrite> files);

}  // namespace hexdual
