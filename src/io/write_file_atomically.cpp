#include "hexdual/io/write_file_atomically.h"

#include "hexdual/io/file_error.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace hexdual {

namespace {

namespace fs = std::filesystem;

// Refuses the write of `path`: `why`, and the errno behind it (0 when it is not the system's).
[[noreturn]] void cannot_write(const fs::path& path, const std::string& why, int error_number) {
  throw FileError(path, fmt::format("cannot write '{}': {}", path.string(), why), error_number);
}

[[noreturn]] void cannot_write(const fs::path& path, int error_number) {
  cannot_write(path, std::strerror(error_number), error_number);
}

// A copy into the target that failed part-way: the temporary, which is whole, is kept (the message names it).
class CopyFailed : public FileError {
 public:
  using FileError::FileError;
};

// The file a chain of symbolic links ends at (itself when `path` is no link); it need not exist.
fs::path link_target(const fs::path& path) {
  fs::path at = path;
  for (int hops = 0; hops < 40; ++hops) {  // 40: Linux's own limit on links followed in one lookup
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(at, error))) return at;
    const fs::path next = fs::read_symlink(at, error);
    if (error) cannot_write(path, error.message(), error.value());
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  cannot_write(path, "too many levels of symbolic links", ELOOP);
}

// Where and how a write to `path` goes.
struct Target {
  fs::path file;             // the file written (links followed)
  bool direct = false;       // no temporary at all: a device or a pipe
  bool copy_in = false;      // the finished temporary is copied into the file rather than renamed onto it
  fs::path temporary_folder; // where the temporary goes: beside the file, or the system's temporary folder
};

// Whether a link of `path`'s chain is a file descriptor's name (/dev/stdout, /dev/fd/N, /proc/self/fd/N).
bool is_descriptor_link(const fs::path& path) {
  fs::path at = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code error;
    const std::string text = fs::absolute(at, error).lexically_normal().string();
    const bool named_fd = text == "/dev/stdout" || text == "/dev/stderr" || text == "/dev/stdin" ||
                          text.starts_with("/dev/fd/") || (text.starts_with("/proc/") && text.find("/fd/") != std::string::npos);
    if (named_fd) return true;
    if (!fs::is_symlink(fs::symlink_status(at, error))) return false;
    const fs::path next = fs::read_symlink(at, error);
    if (error) return false;
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  return false;
}

Target target_of(const fs::path& path) {
  std::error_code error;
  const fs::file_status followed = fs::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory) cannot_write(path, error.message(), error.value());
  if (fs::is_directory(followed)) cannot_write(path, "it is a folder", EISDIR);
  const bool exists = fs::exists(followed);
  // A device, a pipe or a terminal (/dev/null, a FIFO, /dev/stdout on a pipe) is written where it is:
  // renaming a file onto it would replace it.
  if (exists && !fs::is_regular_file(followed)) return {path, true, false, {}};
  // A standard stream redirected to a file: the file is the caller's, shared with whatever else goes to the
  // stream, and neither replacing it nor writing into it beside that is right.
  if (exists && is_descriptor_link(path))
    cannot_write(path, fmt::format("it is a file descriptor open on the file '{}': give that file as the output",
                                   fs::weakly_canonical(path, error).string()),
                 0);
  Target target{link_target(path), false, false, {}};
  if (exists && ::access(target.file.c_str(), W_OK) != 0) cannot_write(path, errno);
  target.temporary_folder = target.file.has_parent_path() ? target.file.parent_path() : fs::path(".");
  if (::access(target.temporary_folder.c_str(), W_OK) != 0) {
    const int refused = errno;
    if (!exists)
      cannot_write(path,
                   fmt::format("the folder '{}' takes no new file: {}", target.temporary_folder.string(),
                               std::strerror(refused)),
                   refused);
    // The file may be written, though no temporary can go beside it: build it elsewhere, copy it in.
    target.temporary_folder = fs::temp_directory_path(error);
    if (error) cannot_write(path, "its folder takes no temporary file, and there is no temporary folder", refused);
    target.copy_in = true;
  }
  return target;
}

// A name in `folder` for a temporary of `path` that no other writer in this process or another one is
// using: the process id and 64 random bits (no counter: the library keeps no global state). The name is cut
// so that the whole stays within the 255 bytes a file name may have.
fs::path temporary_for(const fs::path& path, const fs::path& folder) {
  std::random_device entropy;
  const std::uint64_t salt = (std::uint64_t{entropy()} << 32U) ^ entropy();
  const std::string name = path.filename().string().substr(0, 200);
  return folder / fmt::format(".{}.tmp-{}-{:016x}", name, ::getpid(), salt);
}

// Gives `temp` the permission bits of the file it is about to replace, if there is one.
void keep_permissions(const fs::path& target, const fs::path& temp) {
  std::error_code error;
  const fs::file_status existing = fs::status(target, error);
  if (error || !fs::is_regular_file(existing)) return;
  fs::permissions(temp, existing.permissions(), fs::perm_options::replace, error);
  // A failure keeps the fresh file's default bits: not worth refusing the write.
}

// Copies file `from` into `to`, truncating `to` first when `truncate` (a regular file), with no other change
// to `to` (its inode, owner and bits stay). Returns 0 or the errno of the failure.
int copy_contents(const fs::path& from, const fs::path& to, bool truncate) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return errno;
  const int out = ::open(to.c_str(), O_WRONLY | O_CLOEXEC | (truncate ? O_TRUNC : 0));
  if (out < 0) {
    const int error = errno;
    ::close(in);
    return error;
  }
  std::array<char, 1 << 16> buffer;
  int error = 0;
  while (error == 0) {
    const ssize_t got = ::read(in, buffer.data(), buffer.size());
    if (got == 0) break;
    if (got < 0) {
      if (errno != EINTR) error = errno;
      continue;
    }
    for (ssize_t done = 0; done < got && error == 0;) {
      const ssize_t put = ::write(out, buffer.data() + done, static_cast<std::size_t>(got - done));
      if (put >= 0) done += put;
      else if (errno != EINTR) error = errno;
    }
  }
  ::close(in);
  if (::close(out) != 0 && error == 0) error = errno;
  return error;
}

// Copies the finished temporary into the existing target, which keeps the target's inode: its owner, its
// other hard links, a bind mount. Only this copy can be cut short, not the writing of the data; if it is,
// the temporary, which is whole, is kept and named in the error.
void copy_into(const fs::path& temp, const fs::path& target, const fs::path& path) {
  if (const int error = copy_contents(temp, target, true); error != 0)
    throw CopyFailed(path,
                     fmt::format("cannot write '{}': {} while copying the new file into it, which is now "
                                 "incomplete; the whole new file is '{}'",
                                 path.string(), std::strerror(error), temp.string()),
                     error);
  std::error_code ignored;
  fs::remove(temp, ignored);
}

// Puts the finished temporary in the target's place: by rename, or by copy when a rename would change
// what the target is (another owner's file, one with other hard links) or is not allowed (a sticky
// folder, a bind-mounted file, another file system).
void replace_with(const fs::path& temp, const Target& target, const fs::path& path) {
  struct stat existing {};
  const bool exists = ::stat(target.file.c_str(), &existing) == 0;
  const bool keep_inode = target.copy_in || (exists && (existing.st_nlink > 1 || existing.st_uid != ::geteuid()));
  if (!keep_inode) {
    if (::rename(temp.c_str(), target.file.c_str()) == 0) return;
    const int error = errno;
    if (!exists || (error != EPERM && error != EBUSY && error != EXDEV && error != EACCES))
      cannot_write(path, error);
  }
  copy_into(temp, target.file, path);
}

// Writes the file `file` by `write`; `path` names it in errors.
void write_stream_to(const fs::path& file, const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    const int refused = errno;
    throw FileError(path, fmt::format("cannot open '{}' for writing: {}", path.string(), std::strerror(refused)), refused);
  }
  write(out);
  out.flush();
  if (!out) {
    const int failed = errno;
    cannot_write(path, failed != 0 ? std::strerror(failed) : "the data could not all be written", failed);
  }
}

// Removes the temporaries that are still there (those put in place are gone), except number `kept`.
void remove_temporaries(const std::vector<fs::path>& temps, std::size_t kept) {
  for (std::size_t i = 0; i < temps.size(); ++i) {
    std::error_code ignored;
    if (!temps[i].empty() && i != kept) fs::remove(temps[i], ignored);
  }
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const Target target = target_of(path);
  if (target.direct) {
    // A writer that makes files (netCDF) may seek, or remove what it cannot finish: it writes a temporary
    // in the system's temporary folder, which is then streamed into the device or pipe.
    std::error_code error;
    const fs::path temp = temporary_for(path, fs::temp_directory_path(error));
    if (error) cannot_write(path, "there is no temporary folder to build it in", error.value());
    try {
      write(temp);
      if (const int failed = copy_contents(temp, target.file, false); failed != 0) cannot_write(path, failed);
    } catch (...) {
      fs::remove(temp, error);
      throw;
    }
    fs::remove(temp, error);
    return;
  }
  const fs::path temp = temporary_for(target.file, target.temporary_folder);
  try {
    write(temp);
    keep_permissions(target.file, temp);
    replace_with(temp, target, path);
  } catch (const CopyFailed&) {
    throw;  // the temporary is whole and named in the message
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void write_stream_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  if (target_of(path).direct) return write_stream_to(path, path, write);  // a device or pipe, as it is
  write_file_atomically(path, [&](const fs::path& file) { write_stream_to(file, path, write); });
}

void write_streams_atomically(std::span<const StreamToWrite> files) {
  std::vector<Target> targets;
  for (const StreamToWrite& file : files) targets.push_back(target_of(file.path));
  std::vector<fs::path> temps(files.size());
  std::size_t placed = 0;  // the temporaries before this one are in place, under their targets' names
  try {
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (targets[i].direct) continue;  // a device or pipe: written last, once the others are safe
      temps[i] = temporary_for(targets[i].file, targets[i].temporary_folder);
      write_stream_to(temps[i], files[i].path, files[i].write);
      keep_permissions(targets[i].file, temps[i]);
    }
    for (; placed < files.size(); ++placed)
      if (!targets[placed].direct) replace_with(temps[placed], targets[placed], files[placed].path);
    for (std::size_t i = 0; i < files.size(); ++i)
      if (targets[i].direct) write_stream_to(targets[i].file, files[i].path, files[i].write);
  } catch (const CopyFailed&) {
    remove_temporaries(temps, placed);  // the one whose copy failed is whole and named in the message
    throw;
  } catch (...) {
    remove_temporaries(temps, files.size());
    throw;
  }
}

}  // namespace hexdual
