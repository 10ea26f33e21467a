// hexdual refine IN -o OUT [--parts K] [--curved [--feature-angle DEG]]: every hex into K^3 hexes, every sheet diced into K (ops/refine_uniformly.h).
#include <fmt/core.h>

#include "cli_support.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/refine_uniformly.h"

namespace hexdual::cli {

void add_refine_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "refine", "refine uniformly: every hex into K^3 hexes (every sheet diced into K; labels kept)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto parts = std::make_shared<int>(2);
  auto refine_options = std::make_shared<RefineOptions>();
  command->add_option("IN", *input, "input mesh")->required();
  command->add_option("-o,--output", *output, "output mesh")->required();
  command->add_option("--parts", *parts, "pieces of each edge, 2 to 10 (default 2: each hex into 8)")
      ->check(CLI::Range(2, max_refine_parts));
  command->add_flag("--curved", refine_options->curved_boundary,
                    "put the new boundary vertices on curves through the boundary (smooth surfaces and creases "
                    "followed) rather than on the straight edges");
  command->add_option("--feature-angle", refine_options->feature_angle_degrees,
                      "with --curved: boundary edges whose faces' normals differ by more degrees are creases "
                      "(default 30; more than 0, less than 180)")
      ->needs("--curved");
  command->callback([&options, &exit_code, input, output, parts, refine_options] {
    check_output_path(*output, "-o");
    if (!(refine_options->feature_angle_degrees > 0.0 && refine_options->feature_angle_degrees < 180.0))
      throw CliError(exit_bad_input, "--feature-angle: must be more than 0 and less than 180 degrees");
    ReadResult read = load_mesh(*input, options);
    warn_about_read_findings(*input, read);
    HexMesh& mesh = read.mesh;
    WriteOptions write_options = keeping_file_numbers(read.report, *input);
    const std::size_t before = mesh.topology().num_hexes();
    TopologyChange change;
    try {
      TerminalProgress progress(options, "refining");
      change = refine_uniformly(mesh, *parts, progress.callback(), *refine_options);
    } catch (const OperationError& error) {
      throw CliError(exit_failed, error.what());
    }
    warn_about_lost_quad_labels(change, "refine");
    carry_numbers_to_successors(write_options.hex_numbers, change.replaced_hexes);
    say(options, fmt::format("refined {} into {}\n", counted(before, "hex", "hexes"),
                             counted(mesh.topology().num_hexes(), "hex", "hexes")));
    save_mesh(*output, mesh, options, write_options);
    warn_if_hexes_are_invalid(mesh, *output, false);
    say(options, fmt::format("wrote {} ({})\n", *output, counted(mesh.topology().num_hexes(), "hex", "hexes")));
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
