// hexdual info FILE [--json]: counts, topology, quality and findings of a mesh.
#include <fmt/core.h>

#include "cli_support.h"
#include "mesh_report.h"

namespace hexdual::cli {

void add_info_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand("info", "report counts, boundary, Euler characteristic, parity and quality");
  auto input = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  command->add_option("FILE", *input, "mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->add_flag("--json", *json, "print the report as JSON");
  command->callback([&options, &exit_code, input, json] {
    const ReadResult read = load_mesh(*input, options);
    MeshReport report = make_mesh_report(read);
    report.quality = summarize_quality(read.mesh, all_hex_measures);
    if (*json)
      fmt::print("{}\n", json_text(mesh_report_json(report)));
    else
      say(options, fmt::format("{}\n{}", *input, mesh_report_text(report)));
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
