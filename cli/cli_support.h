// What every hexdual subcommand shares: exit codes, errors, progress on a terminal, loading a mesh.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/operation_call.h"

namespace hexdual::cli {

/// Exit codes, documented in `hexdual --help`.
enum ExitCode : int {
  exit_ok = 0,
  exit_failed = 1,      ///< the mesh is not valid, an operation's precondition failed, a write was refused
  exit_bad_input = 2,   ///< a file cannot be read or written, or the command line is wrong
  exit_internal = 3,    ///< a bug in hexdual
  exit_out_of_memory = 4,  ///< memory ran out (every edit is all-or-nothing, so nothing was half-changed)
  exit_search_limit = 5,   ///< a search stopped at its limit (compose --max-states): no answer either way
};

/// An error the CLI reports as "hexdual: MESSAGE" and exits with `code`.
class CliError : public std::runtime_error {
 public:
  CliError(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  [[nodiscard]] ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

/// The exit codes and the error format, as --help shows them.
inline constexpr const char* exit_codes_help =
    "Exit codes:\n"
    "  0  success (validate: the mesh is a valid cell complex with positive corner Jacobians)\n"
    "  1  validate: the mesh is not valid (info and quality report validity and exit 0); an operation's\n"
    "     precondition failed, a named entity does not exist, a write was refused, or the answer is no\n"
    "     (compare: not isomorphic; compose: no sequence found)\n"
    "  2  a file cannot be read or written, or the command line is wrong\n"
    "  3  an internal error (please report it)\n"
    "  4  out of memory\n"
    "  5  a search stopped at its limit before an answer (compose --max-states): neither yes nor no\n"
    "Errors are printed on stderr as 'hexdual: FILE:LINE: what is wrong'.";

/// Options every subcommand has.
struct GlobalOptions {
  bool quiet = false;
};

/// Shows "LABEL: NN%" on stderr while long work runs, only when stderr is a terminal and not --quiet, and
/// only once the work has taken a moment (quick work, reading a small file, shows nothing).
class TerminalProgress {
 public:
  TerminalProgress(const GlobalOptions& options, std::string label);
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  /// A callback for the library (see ProgressCallback), or an empty one when nothing is shown.
  [[nodiscard]] ProgressCallback callback();
  /// Clears the progress line, so that a message can be printed; the next progress call draws it again.
  void clear();

 private:
  void show(double fraction);
  bool enabled_;
  std::string label_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

/// "FILE:LINE: what is wrong" for a ScriptError (a bad line of a script or recipe), else "FILE: what".
[[nodiscard]] std::string located_error(const std::string& file, const std::invalid_argument& error);

/// Warns on stderr ("hexdual: warning: WHERE: ...") when `selector` names an entity by a point that lies
/// far outside the entity it picks (farther from its centroid than twice the entity's own radius): a
/// likely typo in a coordinate, which would otherwise silently pick some entity at the mesh's edge.
void warn_if_point_is_far(const HexMesh& mesh, const EntitySelector& selector, const std::string& where);

/// Reads a mesh, turning every reading error into CliError(exit_bad_input, "FILE:LINE: ...").
[[nodiscard]] ReadResult load_mesh(const std::filesystem::path& path, const GlobalOptions& options);

/// Prints on stderr, as "hexdual: warning: FILE: ...", the first few findings of severity warning or error
/// that reading `path` produced (e.g. a hex left out for a repeated corner), so that commands which go on
/// with the mesh do not lose them silently, and what the reader read past (other cells, data arrays); info
/// and validate report them themselves.
void warn_about_read_findings(const std::filesystem::path& path, const ReadResult& read);
/// Checks, before any work is done, that a mesh can be written to `path`: a name with a known extension of a
/// writable format, not a folder, in a folder that exists. Throws CliError(exit_bad_input) naming `option`.
void check_output_path(const std::filesystem::path& path, const std::string& option);
/// The same for a text file (a script): not a folder, in a folder that exists; any name.
void check_text_output_path(const std::filesystem::path& path, const std::string& option);
/// Refuses (exit 2) an output of text (a script, a diagram) that is one of the input meshes: writing it would
/// replace the mesh.
void check_not_an_input(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs,
                        const std::string& option);
/// Warns on stderr ("hexdual: warning: WHERE: ...") when an operation could not carry the labels of some
/// quads (boundary conditions) to successors (TopologyChange::lost_quad_labels).
void warn_about_lost_quad_labels(const TopologyChange& change, const std::string& where);
/// Options that write a mesh read as `read` (and edited in place since) with the file's node and element
/// numbers, when the file numbers them itself (Abaqus, Gmsh, Exodus, VTK's GlobalNodeId and GlobalElementId:
/// ReadReport::vertex_numbers_are_ids, hex_numbers_are_ids); new entities get numbers after the largest.
/// Numbers that are positions are not kept: such meshes are written numbered 1, 2, ... as before.
/// Numbers that repeat cannot be kept: that is warned about on stderr, naming `input`. The names the file
/// gives its labels (Abaqus sets, Exodus blocks and sets) go with them, for the writers that name sets.
[[nodiscard]] WriteOptions keeping_file_numbers(const ReadReport& read, const std::filesystem::path& input);
/// A validator for an option that takes a finite number above 0 (CLI::PositiveNumber lets nan through).
[[nodiscard]] CLI::Validator finite_positive_number();
/// A number >= 1, infinity included (a factor whose infinity means no limit); nan and text are refused.
[[nodiscard]] CLI::Validator factor_at_least_one();
/// `text` cut to 200 characters ("..." after): what a message quotes of a user's token or call.
[[nodiscard]] std::string shortened(std::string_view text);
/// Warns on stderr, even with --quiet, when hexes of a mesh an edit wrote to `output` are inverted or
/// degenerate (scaled Jacobian <= 0): the topology is what was asked for, but analysis will refuse it.
void warn_if_hexes_are_invalid(const HexMesh& mesh, const std::filesystem::path& output, bool smoothed);
/// Holds back Ctrl-C and the other signals that end a process (INT, TERM, HUP, QUIT) while it lives, so
/// that a write's temporary file is renamed or removed before they take effect: an interrupted write
/// leaves the old file and no stray temporary. A signal that arrives meanwhile is delivered at the end.
class DeferredSignals {
 public:
  DeferredSignals();
  ~DeferredSignals();
  DeferredSignals(const DeferredSignals&) = delete;
  DeferredSignals& operator=(const DeferredSignals&) = delete;

 private:
  sigset_t previous_{};
};

/// Writes a mesh; a refused state is CliError(exit_failed), an I/O error CliError(exit_bad_input).
void save_mesh(const std::filesystem::path& path, const HexMesh& mesh, const GlobalOptions& options,
               const WriteOptions& write_options = {});
/// Writes a text file (an SVG, a script) as save_mesh writes a mesh: whole or not at all, an I/O error
/// CliError(exit_bad_input).
void save_text(const std::filesystem::path& path, const std::string& text);
/// Writes several text files together: all of them or, on an error, none.
void save_texts(const std::vector<std::pair<std::filesystem::path, std::string>>& files);
/// Flushes stdout and reports a failed write to it (a full disk, a closed file) as CliError(exit_bad_input):
/// output that did not arrive is an error, not a success.
void check_stdout_written();

/// Prints on stderr, dropping what stderr cannot take (closed, a full disk) instead of throwing as
/// fmt::print does: a warning that cannot be shown must not stop the command.
template <class... Args>
void print_stderr(fmt::format_string<Args...> format, Args&&... args) {
  const std::string text = fmt::format(format, std::forward<Args>(args)...);
  (void)std::fwrite(text.data(), 1, text.size(), stderr);
}

/// JSON text for stdout, `indent` spaces a level (-1: one line). A string that is not UTF-8 (a Latin-1 set
/// name in a file) has its bad bytes replaced by U+FFFD rather than failing the command.
[[nodiscard]] std::string json_text(const nlohmann::json& value, int indent = 2);

/// "1 hex", "8 hexes": a count with its noun in the right number.
[[nodiscard]] std::string counted(std::size_t n, std::string_view one, std::string_view many);

/// Prints to stdout unless --quiet.
void say(const GlobalOptions& options, const std::string& text);

/// Each subcommand registers itself on the app; `exit_code` receives the code its callback ends with.
void add_info_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_validate_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_convert_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_generate_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_dual_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_sheet_diagram_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_apply_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_compare_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_quality_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_flip_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_smooth_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_compose_command(CLI::App& app, const GlobalOptions& options, int& exit_code);
void add_refine_command(CLI::App& app, const GlobalOptions& options, int& exit_code);

}  // namespace hexdual::cli
