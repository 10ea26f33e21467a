// hexdual quality FILE [--json] [--measure NAME]... [--per-hex]: the Verdict quality measures of every hex,
// summarised (min, mean, max, degenerate count, histogram) and optionally listed hex by hex.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "hexdual/geometry/quality_summary.h"
#include "mesh_report.h"

namespace hexdual::cli {

namespace {

std::vector<std::string> all_measure_names() {
  std::vector<std::string> names;
  for (HexMeasure measure : all_hex_measures) names.emplace_back(measure_name(measure));
  return names;
}

/// The measures named on the command line, in the order given, each once; all six when none is named.
std::vector<HexMeasure> chosen_measures(const std::vector<std::string>& names) {
  if (names.empty()) return {all_hex_measures.begin(), all_hex_measures.end()};
  std::vector<HexMeasure> measures;
  for (const std::string& name : names) {
    const std::optional<HexMeasure> measure = measure_from_name(name);
    if (!measure)
      throw CliError(exit_bad_input, fmt::format("unknown measure '{}' (the measures are {})", name,
                                                 fmt::join(all_measure_names(), ", ")));
    if (std::find(measures.begin(), measures.end(), *measure) == measures.end()) measures.push_back(*measure);
  }
  return measures;
}

nlohmann::json value_json(const QualityValue& v) { return v.degenerate ? nlohmann::json(nullptr) : nlohmann::json(v.value); }

std::string value_text(const QualityValue& v) { return v.degenerate ? "degenerate" : fmt::format("{:.6g}", v.value); }

}  // namespace

void add_quality_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "quality",
      "hex quality with Verdict's (VTK's) definitions: scaled_jacobian, jacobian, edge_ratio, skew, taper, shape");
  command->footer(
      "A value that divides by a zero length (a collapsed edge or principal axis) is reported as degenerate "
      "(null in JSON) and left out of the summary, where Verdict would return 1e30. edge_ratio takes the "
      "longest of all 12 edges, as Verdict documents (VTK 9.1 looks at 6 of them). Exits 0 whatever the "
      "quality; hexdual validate judges validity.\n\n" + std::string(exit_codes_help));
  auto input = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto per_hex = std::make_shared<bool>(false);
  auto names = std::make_shared<std::vector<std::string>>();
  command->add_option("FILE", *input, "mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->add_flag("--json", *json, "print the report as JSON");
  command->add_option("--measure", *names,
                      fmt::format("only this measure (repeatable): {}", fmt::join(all_measure_names(), ", ")))
      ->allow_extra_args(false);  // one name per --measure, so that FILE may follow
  command->add_flag("--per-hex", *per_hex,
                    "also list every hex's values, by hexdual's id (from 0, in file order) and, where the file "
                    "numbers its elements itself (Abaqus, Gmsh, Exodus's elem_num_map, VTK's GlobalElementId), by the "
                    "file's number");
  command->callback([&options, &exit_code, input, json, per_hex, names] {
    const std::vector<HexMeasure> measures = chosen_measures(*names);
    const ReadResult read = load_mesh(*input, options);
    const HexMesh& mesh = read.mesh;
    std::vector<std::vector<QualityValue>> values;
    std::vector<MeasureSummary> summaries;
    for (HexMeasure measure : measures) {
      values.push_back(measure_values(mesh, measure));
      summaries.push_back(summarize_measure(measure, values.back()));
    }
    const QualitySummary validity = summarize_scaled_jacobian(mesh);
    std::vector<int> hex_indices;
    for (HexHandle h : mesh.topology().hexes()) hex_indices.push_back(h.index());
    const FileNumbers& file_numbers = read.report.hex_numbers;
    // A column of the file's own numbers, when it numbers its elements (Abaqus, Gmsh): not for positions
    // from 0 or 1.
    const bool show_numbers = numbers_differ_from_handles(file_numbers) &&
                              (!file_numbers.numbers.empty() || file_numbers.first > 1);

    if (*json) {
      nlohmann::json report = {{"file", *input},
                               {"hexes", mesh.topology().num_hexes()},
                               {"inverted", validity.num_inverted},
                               {"measures", quality_json(summaries)}};
      if (*per_hex) {
        nlohmann::json listing = {{"hex", hex_indices}};
        if (show_numbers) {
          nlohmann::json numbers = nlohmann::json::array();
          for (int h : hex_indices) numbers.push_back(file_numbers.number(static_cast<std::size_t>(h)));
          listing["file_number"] = std::move(numbers);
          listing["file_noun"] = file_numbers.noun;
        }
        for (std::size_t m = 0; m < measures.size(); ++m) {
          nlohmann::json column = nlohmann::json::array();
          for (const QualityValue& v : values[m]) column.push_back(value_json(v));
          listing[std::string(measure_name(measures[m]))] = std::move(column);
        }
        report["per_hex"] = std::move(listing);
      }
      fmt::print("{}\n", json_text(report));
      exit_code = exit_ok;
      return;
    }

    std::string text;
    if (*per_hex) {
      text += fmt::format("{:>8}", "hex");
      if (show_numbers) text += fmt::format(" {:>12}", file_numbers.noun);
      for (HexMeasure measure : measures) text += fmt::format(" {:>16}", measure_name(measure));
      text += "\n";
      for (std::size_t i = 0; i < hex_indices.size(); ++i) {
        text += fmt::format("{:>8}", hex_indices[i]);
        if (show_numbers) text += fmt::format(" {:>12}", file_numbers.number(static_cast<std::size_t>(hex_indices[i])));
        for (const auto& column : values) text += fmt::format(" {:>16}", value_text(column[i]));
        text += "\n";
      }
    }
    text += fmt::format("{}: {}, {} inverted (some corner Jacobian <= 0, not degenerate), {} degenerate (no scaled Jacobian)\n",
                        *input, counted(mesh.topology().num_hexes(), "hex", "hexes"), validity.num_inverted,
                        validity.num_degenerate);
    text += quality_table_text(summaries);
    for (const MeasureSummary& summary : summaries) text += histogram_text(summary);
    say(options, text);
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
