#include "hexdual/io/write_file_atomically.h"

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

[[noreturn]] void cannot_write(const fs::path& path, const std::string& why) {
  throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), why));
}

// The file a chain of symbolic links ends at (itself when `path` is no link); it need not exist.
fs::path link_target(const fs::path& path) {
  fs::path at = path;
  for (int hops = 0; hops < 40; ++hops) {  // 40: Linux's own limit on links followed in one lookup
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(at, error))) return at;
    const fs::path next = fs::read_symlink(at, error);
    if (error) cannot_write(path, error.message());
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  cannot_write(path, "too many levels of symbolic links");
}

// Where and how a write to `path` goes.
struct Target {
  fs::path file;          // the file written (links followed)
  bool in_place = false;  // no temporary: a device or pipe, or a file in a folder that takes no new file
};

Target target_of(const fs::path& path) {
  std::error_code error;
  const fs::file_status followed = fs::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory) cannot_write(path, error.message());
  if (fs::is_directory(followed)) cannot_write(path, "it is a folder");
  const bool exists = fs::exists(followed);
  // A device, a pipe or /dev/stdout is written where it is: renaming a file onto it would replace it.
  if (exists && !fs::is_regular_file(followed)) return {path, true};
  Target target{link_target(path), false};
  if (exists && ::access(target.file.c_str(), W_OK) != 0) cannot_write(path, std::strerror(errno));
  const fs::path folder = target.file.has_parent_path() ? target.file.parent_path() : fs::path(".");
  if (::access(folder.c_str(), W_OK) != 0) {
    if (!exists) cannot_write(path, fmt::format("the folder '{}' takes no new file: {}", folder.string(), std::strerror(errno)));
    target.in_place = true;  // the file may be written, though no temporary can go beside it
  }
  return target;
}

// A name beside `path` that no other writer in this process or another one is using: the process id and
// 64 random bits (no counter: the library keeps no global state). The name is cut so that the whole stays
// within the 255 bytes a file name may have.
fs::path temporary_beside(const fs::path& path) {
  std::random_device entropy;
  const std::uint64_t salt = (std::uint64_t{entropy()} << 32U) ^ entropy();
  const std::string name = path.filename().string().substr(0, 200);
  fs::path temp = path;
  temp.replace_filename(fmt::format(".{}.tmp-{}-{:016x}", name, ::getpid(), salt));
  return temp;
}

// Gives `temp` the permission bits of the file it is about to replace, if there is one.
void keep_permissions(const fs::path& target, const fs::path& temp) {
  std::error_code error;
  const fs::file_status existing = fs::status(target, error);
  if (error || !fs::is_regular_file(existing)) return;
  fs::permissions(temp, existing.permissions(), fs::perm_options::replace, error);
  // A failure keeps the fresh file's default bits: not worth refusing the write.
}

// Copies the finished temporary into the existing target, which keeps the target's inode: its owner, its
// other hard links, a bind mount. Only this copy can be cut short, not the writing of the data.
void copy_into(const fs::path& temp, const fs::path& target, const fs::path& path) {
  std::ifstream in(temp, std::ios::binary);
  std::ofstream out(target, std::ios::binary | std::ios::trunc);
  if (!in || !out) cannot_write(path, std::strerror(errno));
  out << in.rdbuf();
  out.flush();
  if (!out) cannot_write(path, std::strerror(errno));
}

// Puts the finished temporary in the target's place: by rename, or by copy when a rename would change
// what the target is (another owner's file, one with other hard links) or is not allowed (a sticky
// folder, a bind-mounted file, another file system).
void replace_with(const fs::path& temp, const fs::path& target, const fs::path& path) {
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  const bool keep_inode = exists && (existing.st_nlink > 1 || existing.st_uid != ::geteuid());
  if (!keep_inode) {
    if (::rename(temp.c_str(), target.c_str()) == 0) return;
    const int error = errno;
    if (!exists || (error != EPERM && error != EBUSY && error != EXDEV && error != EACCES))
      cannot_write(path, std::strerror(error));
  }
  copy_into(temp, target, path);
  std::error_code ignored;
  fs::remove(temp, ignored);
}

// Writes the file `file` by `write`; `path` names it in errors.
void write_stream_to(const fs::path& file, const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing: {}", path.string(), std::strerror(errno)));
  write(out);
  out.flush();
  if (!out) cannot_write(path, std::strerror(errno));
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const Target target = target_of(path);
  if (target.in_place) return write(target.file);
  const fs::path temp = temporary_beside(target.file);
  try {
    write(temp);
    keep_permissions(target.file, temp);
    replace_with(temp, target.file, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void write_stream_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  write_file_atomically(path, [&](const fs::path& file) { write_stream_to(file, path, write); });
}

void write_streams_atomically(std::span<const StreamToWrite> files) {
  std::vector<Target> targets;
  for (const StreamToWrite& file : files) targets.push_back(target_of(file.path));
  std::vector<fs::path> temps(files.size());
  try {
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (targets[i].in_place) continue;  // written last, once the others are safe
      temps[i] = temporary_beside(targets[i].file);
      write_stream_to(temps[i], files[i].path, files[i].write);
      keep_permissions(targets[i].file, temps[i]);
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (targets[i].in_place) write_stream_to(targets[i].file, files[i].path, files[i].write);
      else replace_with(temps[i], targets[i].file, files[i].path);
    }
  } catch (...) {
    for (const fs::path& temp : temps) {
      std::error_code ignored;
      if (!temp.empty()) fs::remove(temp, ignored);  // those put in place already are gone under this name
    }
    throw;
  }
}

}  // namespace hexdual
