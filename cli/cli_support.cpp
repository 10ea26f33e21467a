#include "cli_support.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <new>

namespace hexdual::cli {

TerminalProgress::TerminalProgress(const GlobalOptions& options, std::string label)
    : enabled_(!options.quiet && isatty(fileno(stderr)) != 0), label_(std::move(label)) {}

TerminalProgress::~TerminalProgress() {
  if (enabled_ && last_percent_ >= 0) fmt::print(stderr, "\r\033[K");
}

ProgressCallback TerminalProgress::callback() {
  if (!enabled_) return {};
  return [this](double fraction) { show(fraction); };
}

void TerminalProgress::show(double fraction) {
  const int percent = static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0));
  if (percent == last_percent_) return;
  last_percent_ = percent;
  fmt::print(stderr, "\r{}: {:3d}%", label_, percent);
  std::fflush(stderr);
}

ReadResult load_mesh(const std::filesystem::path& path, const GlobalOptions& options) {
  try {
    if (!can_read(format_for_path(path)))
      throw CliError(exit_bad_input, path.string() + ": this format can be written but not read");
    TerminalProgress progress(options, "reading " + path.filename().string());
    ReadOptions read_options;
    read_options.progress = progress.callback();
    return read_mesh(path, read_options);
  } catch (const CliError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // main() reports it
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

void save_mesh(const std::filesystem::path& path, const HexMesh& mesh, const GlobalOptions& options,
               const WriteOptions& write_options) {
  try {
    TerminalProgress progress(options, "writing " + path.filename().string());
    WriteOptions with_progress = write_options;
    with_progress.progress = progress.callback();
    write_mesh(path, mesh, with_progress);
  } catch (const UnrepresentableError& error) {
    throw CliError(exit_failed, path.string() + ": " + error.what());
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, path.string() + ": " + error.what());
  } catch (const std::bad_alloc&) {
    throw;  // main() reports it
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

void say(const GlobalOptions& options, const std::string& text) {
  if (!options.quiet) fmt::print("{}", text);
}

}  // namespace hexdual::cli
