#include "hexdual/io/write_file_atomically.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <vector>
#include <unistd.h>

namespace hexdual {

namespace {

namespace fs = std::filesystem;

// The file a chain of symbolic links ends at (itself when `path` is no link); it need not exist.
fs::path link_target(const fs::path& path) {
  fs::path at = path;
  for (int hops = 0; hops < 40; ++hops) {  // 40: Linux's own limit on links followed in one lookup
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(at, error))) return at;
    const fs::path next = fs::read_symlink(at, error);
    if (error) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), error.message()));
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  throw std::runtime_error(fmt::format("cannot write '{}': too many levels of symbolic links", path.string()));
}

// A name beside `path` that no other writer in this process or another one is using: the process id and
// 64 random bits (no counter: the library keeps no global state).
fs::path temporary_beside(const fs::path& path) {
  std::random_device entropy;
  const std::uint64_t salt = (std::uint64_t{entropy()} << 32U) ^ entropy();
  fs::path temp = path;
  temp.replace_filename(fmt::format(".{}.tmp-{}-{:016x}", path.filename().string(), ::getpid(), salt));
  return temp;
}

// Gives `temp` the permission bits of the file it is about to replace, if there is one.
void keep_permissions(const fs::path& target, const fs::path& temp) {
  std::error_code error;
  const fs::file_status existing = fs::status(target, error);
  if (error || !fs::is_regular_file(existing)) return;
  fs::permissions(temp, existing.permissions(), fs::perm_options::replace, error);
  // A failure (another owner's file) keeps the fresh file's default bits: not worth refusing the write.
}

// The file to replace for `path` (links followed); not a folder.
fs::path checked_target(const fs::path& path) {
  fs::path target = link_target(path);
  if (fs::is_directory(target)) throw std::runtime_error(fmt::format("cannot write '{}': it is a folder", path.string()));
  return target;
}

// Writes the file `temp` by `write`; `path` names it in errors.
void write_stream_to(const fs::path& temp, const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing: {}", path.string(), std::strerror(errno)));
  write(out);
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const fs::path target = checked_target(path);
  const fs::path temp = temporary_beside(target);
  try {
    write(temp);
    keep_permissions(target, temp);
    std::error_code renamed;
    fs::rename(temp, target, renamed);
    if (renamed) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), renamed.message()));
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void write_stream_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  write_file_atomically(path, [&](const fs::path& temp) { write_stream_to(temp, path, write); });
}

void write_streams_atomically(std::span<const StreamToWrite> files) {
  std::vector<fs::path> targets, temps;
  for (const StreamToWrite& file : files) targets.push_back(checked_target(file.path));
  try {
    for (std::size_t i = 0; i < files.size(); ++i) {
      temps.push_back(temporary_beside(targets[i]));
      write_stream_to(temps.back(), files[i].path, files[i].write);
      keep_permissions(targets[i], temps.back());
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::error_code renamed;
      fs::rename(temps[i], targets[i], renamed);
      if (renamed) throw std::runtime_error(fmt::format("cannot write '{}': {}", files[i].path.string(), renamed.message()));
    }
  } catch (...) {
    for (const fs::path& temp : temps) {
      std::error_code ignored;
      fs::remove(temp, ignored);  // those renamed already are gone under this name
    }
    throw;
  }
}

}  // namespace hexdual
