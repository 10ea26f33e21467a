// hexdual generate grid NX NY NZ -o OUT | hexdual generate flip NAME -o OUT
#include <cstdlib>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "cli_support.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"

namespace hexdual::cli {

namespace {

void add_grid(CLI::App& generate, const GlobalOptions& options, int& exit_code) {
  auto* command = generate.add_subcommand("grid", "a structured NX x NY x NZ block of unit hexes");
  auto grid = std::make_shared<GridOptions>();
  auto output = std::make_shared<std::string>();
  command->add_option("NX", grid->nx, "hexes along x")->required()->check(CLI::Range(1, 1000000));
  command->add_option("NY", grid->ny, "hexes along y")->required()->check(CLI::Range(1, 1000000));
  command->add_option("NZ", grid->nz, "hexes along z")->required()->check(CLI::Range(1, 1000000));
  auto* jitter = command->add_option("--jitter", grid->jitter,
                                     "move interior vertices by up to this fraction of an edge, at least 0 and below "
                                     "1/6 (so that every hex stays valid)")
                     ->check(CLI::Validator(
                         [](const std::string& text) -> std::string {
                           const double value = std::strtod(text.c_str(), nullptr);  // CLI11 has parsed it
                           return value >= 0.0 && value < max_grid_jitter ? "" : text + " is not in [0, 1/6)";
                         },
                         "in [0, 1/6)"));
  command->add_option("--seed", grid->seed, "seed of the jitter (with --jitter)")->needs(jitter);
  command->add_flag("--label-sides", grid->label_sides,
                    "label the boundary faces by side (1, 2 at x = 0, x = NX; 3, 4 for y; 5, 6 for z), as boundary "
                    "conditions");
  command->add_option("-o,--output", *output, "output mesh")->required();
  command->callback([&options, &exit_code, grid, output] {
    check_output_path(*output, "-o");
    HexMesh mesh;
    try {
      mesh = make_grid(*grid);
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, error.what());
    }
    save_mesh(*output, mesh, options);
    say(options, fmt::format("wrote {} ({})\n", *output, counted(mesh.topology().num_hexes(), "hex", "hexes")));
    exit_code = exit_ok;
  });
}

void add_flip(CLI::App& generate, const GlobalOptions& options, int& exit_code) {
  const std::vector<std::string> names = bern_flip_side_names();
  auto* command = generate.add_subcommand(
      "flip", fmt::format("one side of one of Bern et al.'s six flips, from the 4-cube: {}", fmt::join(names, ", ")));
  auto name = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  command->add_option("NAME", *name, "the side: 30 is one hex, 03 the 7-hex pillow, ...")->required();
  command->add_option("-o,--output", *output, "output mesh")->required();
  command->callback([&options, &exit_code, name, output] {
    check_output_path(*output, "-o");
    HexMesh mesh;
    try {
      mesh = make_bern_flip_side(*name);
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, error.what());
    }
    save_mesh(*output, mesh, options);
    say(options, fmt::format("wrote {} (side {}: {})\n", *output, *name,
                             counted(mesh.topology().num_hexes(), "hex", "hexes")));
    exit_code = exit_ok;
  });
}

}  // namespace

void add_generate_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* generate = app.add_subcommand("generate", "make a mesh: a structured grid, or one side of a Bern flip");
  generate->require_subcommand(1);
  add_grid(*generate, options, exit_code);
  add_flip(*generate, options, exit_code);
}

}  // namespace hexdual::cli
