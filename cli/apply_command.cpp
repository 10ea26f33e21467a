// hexdual apply IN -o OUT --op "fs quad@0.5,0.5,1" ... | --script FILE: dual operations in order.
#include <fmt/core.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "hexdual/geometry/region.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/operation_warnings.h"
#include "smooth_support.h"

namespace hexdual::cli {

namespace {

std::vector<OperationCall> gather_calls(const std::vector<std::string>& ops, const std::string& script) {
  std::vector<OperationCall> calls;
  for (const std::string& op : ops) {
    try {
      calls.push_back(parse_operation(op));
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, fmt::format("--op '{}': {}", shortened(op), error.what()));
    }
  }
  try {
    if (!script.empty()) {
      if (std::filesystem::is_directory(script)) throw CliError(exit_bad_input, script + ": is a folder, not a script");
      std::ifstream in(script, std::ios::binary);
      if (!in) throw CliError(exit_bad_input, script + ": cannot be opened");
      std::ostringstream text;
      text << in.rdbuf();
      std::vector<OperationCall> lines = parse_script(text.str());
      if (lines.empty()) throw CliError(exit_bad_input, script + ": the script holds no operation");
      for (OperationCall& call : lines) calls.push_back(std::move(call));
    }
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, located_error(script, error));
  }
  if (calls.empty()) throw CliError(exit_bad_input, "apply: give at least one --op or a --script");
  return calls;
}

std::string where(const OperationCall& call, const std::string& script) {
  return call.line > 0 ? fmt::format("{}:{}", script, call.line) : fmt::format("--op '{}'", shortened(call.text));
}

// Which earlier operation of the run deleted an id, so that "hex:13 does not exist" can say it did exist
// (ids are the mesh's as the run goes: a script written for the input breaks after an operation deletes).
class DeletedIds {
 public:
  void record(const TopologyChange& change, const std::string& by) {
    forget(EntityKind::vertex, change.created_vertices);
    forget(EntityKind::edge, change.created_edges);
    forget(EntityKind::quad, change.created_quads);
    forget(EntityKind::hex, change.created_hexes);
    remember(EntityKind::vertex, change.deleted_vertices, by);
    remember(EntityKind::edge, change.deleted_edges, by);
    remember(EntityKind::quad, change.deleted_quads, by);
    remember(EntityKind::hex, change.deleted_hexes, by);
  }
  /// " (s.txt:1 fs quad:24 deleted hex:13; ...)" for the first id argument of `call` deleted earlier, else "".
  [[nodiscard]] std::string note(const OperationCall& call) const {
    for (const EntitySelector& argument : call.arguments)
      if (argument.id)
        if (const auto found = deleted_by_.find({argument.kind, *argument.id}); found != deleted_by_.end())
          return fmt::format(" ({} deleted {}; ids are those of the mesh as the run goes)", found->second,
                             argument.text);
    return "";
  }

 private:
  template <class Handle>
  void remember(EntityKind kind, const std::vector<Handle>& handles, const std::string& by) {
    for (Handle h : handles) deleted_by_[{kind, h.index()}] = by;
  }
  template <class Handle>
  void forget(EntityKind kind, const std::vector<Handle>& handles) {
    for (Handle h : handles) deleted_by_.erase({kind, h.index()});
  }
  std::map<std::pair<EntityKind, std::uint32_t>, std::string> deleted_by_;
};

}  // namespace

void add_apply_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "apply", "apply dual operations in order: ap, ap-inverse, fs, fs-inverse, oc, oc-inverse, oc-patch, pillow, "
               "pillow-boundary, extract-sheet, dice-sheet, refine");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto ops = std::make_shared<std::vector<std::string>>();
  auto script = std::make_shared<std::string>();
  command->add_option("IN", *input, "input mesh")->required();
  command->add_option("-o,--output", *output, "output mesh (.ovm keeps every state)")->required();
  command->add_option("--op", *ops,
                      "an operation, e.g. \"fs quad@0.5,0.5,1\", \"ap quad:12\" or \"pillow label=2\" (repeatable; "
                      "every --op runs in the order given, before the --script's lines)");
  command->add_option("--script", *script, "a file with one operation a line ('#' starts a comment), run after the --op operations");
  auto smooth = std::make_shared<bool>(false);
  auto smooth_options = std::make_shared<SmoothCliOptions>();
  auto* smooth_flag =
      command->add_flag("--smooth", *smooth, "after the operations, untangle and smooth around the hexes they changed");
  add_smooth_options(*command, *smooth_options, "with --smooth", smooth_flag);
  command->callback([&options, &exit_code, input, output, ops, script, smooth, smooth_options] {
    std::vector<OperationCall> calls = gather_calls(*ops, *script);
    check_output_path(*output, "-o");
    ReadResult read = load_mesh(*input, options);
    warn_about_read_findings(*input, read);
    HexMesh& mesh = read.mesh;
    // Numbers of the input file ("hex#1017") name the entities as read: resolved before anything changes.
    for (OperationCall& call : calls)
      for (EntitySelector& argument : call.arguments) {
        try {
          argument = resolve_file_number(mesh, argument, read.report.vertex_numbers, read.report.hex_numbers);
        } catch (const OperationError& error) {
          throw CliError(exit_failed, fmt::format("{}: {}: {}", where(call, *script), shortened(call.text), error.what()));
        }
      }
    // The file's numbers go on to the output; a hex an operation re-creates keeps its number.
    WriteOptions write_options = keeping_file_numbers(read.report, *input);
    std::vector<HexHandle> touched;  // by every operation; smoothed once at the end so that later points
                                     // name what they would have named without --smooth
    DeletedIds deleted;
    for (const OperationCall& call : calls) {
      try {
        // A far point or a face shrink that no geometry can make valid still runs, but the user hears of it
        // before smoothing spends its rounds on it: on stderr, even with --quiet.
        for (const std::string& warning : operation_warnings(mesh, call))
          print_stderr("hexdual: warning: {}: {}\n", where(call, *script), warning);
        // The ids a point or file number resolved to are shown: after a pillow two quads share one centroid.
        OperationCall resolved;
        const TopologyChange change = apply_operation(mesh, call, &resolved);
        warn_about_lost_quad_labels(change, fmt::format("{}: {}", where(call, *script), shortened(call.text)));
        carry_numbers_to_successors(write_options.hex_numbers, change.replaced_hexes);
        deleted.record(change, call.line > 0 ? fmt::format("{} {}", where(call, *script), shortened(call.text))
                                             : where(call, *script));
        for (HexHandle h : touched_hexes(mesh.topology(), change)) touched.push_back(h);
        const std::string as_run = resolved.text == call.text ? "" : fmt::format(" = {}", shortened(resolved.text));
        say(options, fmt::format("{}: {}{} (+{} -{} hexes, +{} -{} quads)\n", where(call, *script), shortened(call.text),
                                 as_run, change.created_hexes.size(), change.deleted_hexes.size(),
                                 change.created_quads.size(), change.deleted_quads.size()));
      } catch (const OperationError& error) {
        const std::string note = error.precondition().ends_with("-exists") ? deleted.note(call) : "";
        throw CliError(exit_failed,
                       fmt::format("{}: {}: {}{}", where(call, *script), shortened(call.text), error.what(), note));
      }
    }
    if (*smooth) {
      std::erase_if(touched, [&](HexHandle h) { return !mesh.topology().is_alive(h); });
      say(options, smooth_report_text(smooth_mesh(mesh, touched, false, *smooth_options, options)));
    }
    save_mesh(*output, mesh, options, write_options);
    warn_if_hexes_are_invalid(mesh, *output, *smooth);
    say(options, fmt::format("wrote {} ({})\n", *output, counted(mesh.topology().num_hexes(), "hex", "hexes")));
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
