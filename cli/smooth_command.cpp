// hexdual smooth IN -o OUT [--region hex:1,hex:2 | --all] [--rings K] [--slide-boundary] [--shape-weight W]
//                [--max-stretch F] [--passes N] [--json]
#include <fmt/core.h>

#include "cli_support.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "smooth_support.h"

namespace hexdual::cli {

namespace {

// "hex:1,hex:2,hex@0.5,0.5,0.5": split at commas, a piece without ':' or '@' continuing a point.
std::vector<std::string> region_selectors(const std::vector<std::string>& texts) {
  std::vector<std::string> selectors;
  for (const std::string& text : texts) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const std::string piece = text.substr(start, comma - start);
      if (!selectors.empty() && piece.find_first_of(":@") == std::string::npos &&
          selectors.back().find('@') != std::string::npos)
        selectors.back() += "," + piece;
      else
        selectors.push_back(piece);
      start = comma + 1;
    }
  }
  return selectors;
}

std::vector<HexHandle> region_seeds(const HexMesh& mesh, const std::vector<std::string>& texts, const ReadReport& read) {
  std::vector<HexHandle> seeds;
  for (const std::string& text : region_selectors(texts)) {
    EntitySelector selector;
    try {
      selector = parse_selector(text);
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, std::string("--region: ") + error.what());
    }
    if (selector.kind != EntityKind::hex) throw CliError(exit_bad_input, "--region: '" + text + "' is not a hex");
    try {
      selector = resolve_file_number(mesh, selector, read.vertex_numbers, read.hex_numbers);
      for (std::uint32_t id : select_entities(mesh, selector)) seeds.emplace_back(id);
    } catch (const OperationError& error) {  // the mesh has no such hex: as for apply's and flip's selections
      throw CliError(exit_failed, std::string("--region: ") + error.what());
    }
  }
  return seeds;
}

}  // namespace

void add_smooth_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "smooth", "untangle and smooth a region (or the whole mesh): valid hexes first, then the worst scaled Jacobian");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto region = std::make_shared<std::vector<std::string>>();
  auto all = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  auto smooth = std::make_shared<SmoothCliOptions>();
  command->add_option("IN", *input, "input mesh")->required();
  command->add_option("-o,--output", *output, "output mesh")->required();
  auto* region_option =
      command->add_option("--region", *region, "hexes to start from, e.g. hex:1,hex:2, hex@x,y,z or hex#1017 (the file's element 1017) (repeatable)");
  command->add_flag("--all", *all, "smooth the whole mesh (the default without --region)")->excludes(region_option);
  add_smooth_options(*command, *smooth);
  command->add_flag("--json", *json, "print the report as JSON");
  command->callback([&options, &exit_code, input, output, region, all, json, smooth] {
    check_output_path(*output, "-o");
    ReadResult read = load_mesh(*input, options);
    warn_about_read_findings(*input, read);
    HexMesh& mesh = read.mesh;
    const std::vector<HexHandle> seeds = region_seeds(mesh, *region, read.report);
    const SmoothReport report = smooth_mesh(mesh, seeds, region->empty(), *smooth, options);
    save_mesh(*output, mesh, options, keeping_file_numbers(read.report, *input));
    warn_if_hexes_are_invalid(mesh, *output, true);
    if (*json)
      fmt::print("{}\n", json_text(smooth_report_json(report)));
    else
      say(options, smooth_report_text(report) + fmt::format("wrote {}\n", *output));
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
