// hexdual compare A B [--fix-boundary]: exact isomorphism of two meshes' topologies.
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>

#include "cli_support.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/topology/isomorphism.h"

namespace hexdual::cli {

void add_compare_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "compare", "exit 0 when two meshes are isomorphic (with --fix-boundary: by a map that fixes the boundary); "
                 "the topology only: labels are not compared");
  auto first = std::make_shared<std::string>();
  auto second = std::make_shared<std::string>();
  auto fix_boundary = std::make_shared<bool>(false);
  auto tolerance = std::make_shared<double>(1e-9);
  command->add_option("A", *first, "first mesh")->required();
  command->add_option("B", *second, "second mesh")->required();
  auto* fix = command->add_flag("--fix-boundary", *fix_boundary,
                                 "each boundary vertex of A must map to the boundary vertex of B at the same position");
  command
      ->add_option("--tolerance", *tolerance,
                   "with --fix-boundary: how near two boundary positions must be to match (default 1e-9)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            const double value = std::strtod(text.c_str(), nullptr);
            return std::isfinite(value) && value >= 0 ? std::string() : "must be a finite number >= 0";
          },
          "TOLERANCE >= 0"))
      ->needs(fix);
  command->callback([&options, &exit_code, first, second, fix_boundary, tolerance] {
    const ReadResult a = load_mesh(*first, options);
    const ReadResult b = load_mesh(*second, options);
    const std::string problem =
        *fix_boundary ? boundary_pairing_problem(a.mesh, b.mesh, *tolerance, *first, *second) : std::string();
    if (!problem.empty()) {
      say(options, fmt::format("{} and {}: their boundary vertices do not pair one to one by position within {}: "
                               "{}\n",
                               *first, *second, *tolerance, problem));
      exit_code = exit_failed;
      return;
    }
    const bool isomorphic = *fix_boundary
                                ? find_isomorphism_fixing_boundary(a.mesh, b.mesh, *tolerance).has_value()
                                : find_isomorphism(a.mesh.topology(), b.mesh.topology()).has_value();
    say(options, fmt::format("{} and {} are {}isomorphic{}\n", *first, *second, isomorphic ? "" : "not ",
                             *fix_boundary ? " with the boundary fixed" : ""));
    exit_code = isomorphic ? exit_ok : exit_failed;
  });
}

}  // namespace hexdual::cli
