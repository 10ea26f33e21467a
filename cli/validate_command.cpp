// hexdual validate FILE: exit 0 when the mesh is valid, 1 with the findings printed.
#include <fmt/core.h>

#include "cli_support.h"
#include "mesh_report.h"

namespace hexdual::cli {

void add_validate_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "validate", "check that the mesh is a conformal, manifold cell complex with positive corner Jacobians");
  auto input = std::make_shared<std::string>();
  command->add_option("FILE", *input, "mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->callback([&options, &exit_code, input] {
    const ReadResult read = load_mesh(*input, options);
    const MeshReport report = make_mesh_report(read);
    std::vector<Finding> findings = report.read.findings;
    findings.insert(findings.end(), report.validation.findings.begin(), report.validation.findings.end());
    say(options, findings_text(findings, report.read));
    say(options, fmt::format("{}: {}\n", *input, report.valid ? "valid" : "not valid"));
    exit_code = report.valid ? exit_ok : exit_failed;
  });
}

}  // namespace hexdual::cli
