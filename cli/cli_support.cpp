#include "cli_support.h"

#include <fmt/core.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <vector>

#include "hexdual/geometry/smooth.h"
#include "hexdual/io/read_mesh_isolated.h"
#include "hexdual/io/write_file_atomically.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/operation_warnings.h"

namespace hexdual::cli {

TerminalProgress::TerminalProgress(const GlobalOptions& options, std::string label)
    : enabled_(!options.quiet && isatty(fileno(stderr)) != 0), label_(std::move(label)) {}

TerminalProgress::~TerminalProgress() { clear(); }

void TerminalProgress::clear() {
  if (enabled_ && last_percent_ >= 0) print_stderr("\r\033[K");
  last_percent_ = -1;
}

ProgressCallback TerminalProgress::callback() {
  if (!enabled_) return {};
  return [this](double fraction) { show(fraction); };
}

void TerminalProgress::show(double fraction) {
  constexpr std::chrono::milliseconds quiet_start{300};  // work done sooner draws no line to clear again
  const int percent = static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0));
  if (percent == last_percent_ || std::chrono::steady_clock::now() - started_ < quiet_start) return;
  last_percent_ = percent;
  print_stderr("\r{}: {:3d}%", label_, percent);
  std::fflush(stderr);
}

ReadResult load_mesh(const std::filesystem::path& path, const GlobalOptions& options) {
  try {
    if (!can_read(format_for_path(path)))
      throw CliError(exit_bad_input, path.string() + ": this format can be written but not read");
    // HDF5 can crash or hang on a damaged file: read_mesh_isolated reads such files in a child process.
    TerminalProgress progress(options, "reading " + path.filename().string());
    ReadOptions read_options;
    read_options.progress = progress.callback();
    return read_mesh_isolated(path, read_options);
  } catch (const CliError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // main() reports it
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

std::string located_error(const std::string& file, const std::invalid_argument& error) {
  if (const auto* script = dynamic_cast<const ScriptError*>(&error))
    return fmt::format("{}:{}: {}", file, script->line(), script->message());
  return file + ": " + error.what();
}

void warn_if_point_is_far(const HexMesh& mesh, const EntitySelector& selector, const std::string& where) {
  if (const std::optional<std::string> far = far_point_warning(mesh, selector))
    print_stderr("hexdual: warning: {}: {}\n", where, *far);
}

void warn_about_read_findings(const std::filesystem::path& path, const ReadResult& read) {
  constexpr std::size_t shown = 5;
  std::size_t count = 0;
  for (const Finding& finding : read.report.findings) {
    if (finding.severity == Severity::info) continue;
    if (++count <= shown) print_stderr("hexdual: warning: {}: {}\n", path.string(), finding.message);
  }
  if (count > shown)
    print_stderr("hexdual: warning: {}: and {} more such findings (hexdual validate lists them all)\n",
               path.string(), count - shown);
  // What the mesh does not hold (other cells, data arrays, sections) is lost to what is written from it.
  std::string skipped;
  for (const auto& [what, times] : read.report.skipped) skipped += fmt::format("{}{} x {}", skipped.empty() ? "" : ", ", times, what);
  if (!skipped.empty()) print_stderr("hexdual: warning: {}: read past: {}\n", path.string(), skipped);
}

namespace {

// Reads a number from an option's text; on failure, what is wrong with the text.
std::string read_number(const std::string& text, double& value) {
  try {
    value = std::stod(text);
  } catch (const std::out_of_range&) {
    return "'" + text + "' is out of range";
  } catch (const std::exception&) {
    return "'" + text + "' is not a number";
  }
  return {};
}

}  // namespace

CLI::Validator finite_positive_number() {
  // CLI::PositiveNumber lets nan through and prints its range as 300 digits.
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        if (std::string error = read_number(text, value); !error.empty()) return error;
        return std::isfinite(value) && value > 0.0 ? std::string() : "'" + text + "' must be a finite number above 0";
      },
      "NUMBER > 0");
}

CLI::Validator factor_at_least_one() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        if (std::string error = read_number(text, value); !error.empty()) return error;
        return value >= 1.0 ? std::string() : "'" + text + "' must be a number of at least 1 (inf: no limit)";
      },
      "NUMBER >= 1");
}

std::string shortened(std::string_view text) {
  constexpr std::size_t shown = 200;  // a patch call of several quads, not a runaway token
  return text.size() > shown ? std::string(text.substr(0, shown)) + "..." : std::string(text);
}

void warn_if_hexes_are_invalid(const HexMesh& mesh, const std::filesystem::path& output, bool smoothed) {
  const std::vector<HexHandle> hexes(mesh.topology().hexes().begin(), mesh.topology().hexes().end());
  const RegionQuality quality = region_quality(mesh, hexes);
  if (quality.num_invalid == 0) return;
  print_stderr("hexdual: warning: {}: {} of its {} hexes {} inverted or degenerate (min scaled Jacobian {:.4f}){}\n",
             output.string(), quality.num_invalid, quality.num_hexes, quality.num_invalid == 1 ? "is" : "are",
             quality.min_scaled_jacobian,
             smoothed ? " after smoothing" : "; --smooth or `hexdual smooth` untangles what it can");
}

void warn_about_lost_quad_labels(const TopologyChange& change, const std::string& where) {
  const std::vector<int>& lost = change.lost_quad_labels;
  if (lost.empty()) return;
  std::string labels;
  for (std::size_t i = 0; i < lost.size(); ++i) labels += (i == 0 ? "" : ", ") + std::to_string(lost[i]);
  print_stderr("hexdual: warning: {}: {} lost {} ({}): no successor quad on the same 4 vertices or points\n",
             where, counted(lost.size(), "labelled quad", "labelled quads"), lost.size() == 1 ? "its label" : "their labels",
             labels);
}

void check_output_path(const std::filesystem::path& path, const std::string& option) {
  try {
    (void)format_for_path(path);
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, fmt::format("{}: {}", option, error.what()));
  }
  check_text_output_path(path, option);
}

void check_text_output_path(const std::filesystem::path& path, const std::string& option) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw CliError(exit_bad_input, fmt::format("{}: cannot write '{}': it is a folder", option, path.string()));
  const std::filesystem::path folder = path.parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder, ignored))
    throw CliError(exit_bad_input,
                   fmt::format("{}: cannot write '{}': the folder '{}' does not exist", option, path.string(),
                               folder.string()));
}

void check_not_an_input(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs,
                        const std::string& option) {
  for (const std::filesystem::path& input : inputs) {
    std::error_code error;
    if (std::filesystem::equivalent(output, input, error))
      throw CliError(exit_bad_input, fmt::format("{}: '{}' is the input mesh '{}': writing text there would replace "
                                                 "it; choose another name",
                                                 option, output.string(), input.string()));
  }
}

namespace {

// A number the list gives twice, if any.
std::optional<std::uint64_t> repeated_number(const FileNumbers& numbers) {
  std::vector<std::uint64_t> sorted = numbers.numbers;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice == sorted.end()) return std::nullopt;
  return *twice;
}

}  // namespace

WriteOptions keeping_file_numbers(const ReadReport& read, const std::filesystem::path& input) {
  WriteOptions options;
  const auto keep = [&](const FileNumbers& numbers, bool are_ids, FileNumbers& kept) {
    if (!are_ids) return;
    kept = numbers;
    if (const std::optional<std::uint64_t> twice = repeated_number(numbers))
      print_stderr("hexdual: warning: {}: {} {} is given twice in the file, so the output numbers its {}s "
                         "1, 2, ... instead of as the file does\n",
                 input.string(), numbers.noun, *twice, numbers.noun);
  };
  keep(read.vertex_numbers, read.vertex_numbers_are_ids, options.vertex_numbers);
  keep(read.hex_numbers, read.hex_numbers_are_ids, options.hex_numbers);
  options.label_names = read.label_names;
  options.hex_element_type = read.hex_element_type;
  return options;
}

DeferredSignals::DeferredSignals() {
  sigset_t ending;
  sigemptyset(&ending);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&ending, signal);
  pthread_sigmask(SIG_BLOCK, &ending, &previous_);
}

DeferredSignals::~DeferredSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

void save_text(const std::filesystem::path& path, const std::string& text) {
  try {
    const DeferredSignals deferred;
    write_stream_atomically(path, [&](std::ostream& out) { out << text; });
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

void save_texts(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<StreamToWrite> streams;
  for (const auto& [path, text] : files)
    streams.push_back({path, [&text = text](std::ostream& out) { out << text; }});
  try {
    const DeferredSignals deferred;
    write_streams_atomically(streams);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

void check_stdout_written() {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::ferror(stdout) == 0) return;
  std::clearerr(stdout);
  throw CliError(exit_bad_input, fmt::format("cannot write to standard output: {}",
                                             error != 0 ? std::strerror(error) : "a write failed"));
}

void save_mesh(const std::filesystem::path& path, const HexMesh& mesh, const GlobalOptions& options,
               const WriteOptions& write_options) {
  try {
    const DeferredSignals deferred;
    TerminalProgress progress(options, "writing " + path.filename().string());
    WriteOptions with_progress = write_options;
    with_progress.progress = progress.callback();
    with_progress.warning = [&path, &progress](const std::string& message) {
      progress.clear();
      print_stderr("hexdual: warning: {}: {}\n", path.string(), message);
    };
    write_mesh(path, mesh, with_progress);
  } catch (const UnrepresentableError& error) {
    throw CliError(exit_failed, path.string() + ": " + error.what());
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();  // names the file itself when it is about the file name
    throw CliError(exit_bad_input, what.find(path.string()) != std::string::npos ? what : path.string() + ": " + what);
  } catch (const std::bad_alloc&) {
    throw;  // main() reports it
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

std::string json_text(const nlohmann::json& value, int indent) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string counted(std::size_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

void say(const GlobalOptions& options, const std::string& text) {
  if (!options.quiet) fmt::print("{}", text);
}

}  // namespace hexdual::cli
