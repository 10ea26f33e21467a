// FileError: a file that cannot be read or written, with the system's reason when there is one.
//
// what() names the file and what is wrong ("cannot write 'out.mesh': the folder 'x' takes no new file: No
// such file or directory"); error_number() is the errno behind it (ENOENT, EACCES, ENOSPC, EISDIR...) or 0
// when the reason is not the system's (a file descriptor's name given as the output), so that a caller can
// tell a missing folder from a refused permission: the Python module raises the matching OSError.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hexdual {

class FileError : public std::runtime_error {
 public:
  FileError(std::filesystem::path path, const std::string& message, int error_number = 0)
      : std::runtime_error(message), path_(std::move(path)), error_number_(error_number) {}
  /// The file as the caller named it.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// The errno of the failure, or 0.
  [[nodiscard]] int error_number() const { return error_number_; }

 private:
  std::filesystem::path path_;
  int error_number_;
};

}  // namespace hexdual
