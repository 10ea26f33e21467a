// hexdual convert IN OUT: reads a mesh and writes it in the format OUT's extension names.
#include <fmt/core.h>

#include <filesystem>

#include "cli_support.h"
#include "mesh_report.h"

namespace hexdual::cli {

void add_convert_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand("convert", "convert a mesh between formats (chosen by extension)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto binary = std::make_shared<bool>(false);
  command->add_option("IN", *input, "input mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->add_option("OUT", *output, "output mesh (.mesh .vtk .vtu .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->add_flag("--binary", *binary, "legacy VTK: write BINARY instead of ASCII");
  command->callback([&options, &exit_code, input, output, binary] {
    check_output_path(*output, "OUT");
    if (*binary && std::filesystem::path(*output).extension() != ".vtk")
      throw CliError(exit_bad_input, *output + ": --binary applies to legacy VTK (.vtk) output only");
    const ReadResult read = load_mesh(*input, options);
    warn_about_read_findings(*input, read);
    WriteOptions write_options = keeping_file_numbers(read.report, *input);
    write_options.binary = *binary;
    save_mesh(*output, read.mesh, options, write_options);
    say(options, named_labels_text(read.report));
    say(options, fmt::format("wrote {} ({} vertices, {})\n", *output, read.mesh.topology().num_vertices(),
                             counted(read.mesh.topology().num_hexes(), "hex", "hexes")));
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
