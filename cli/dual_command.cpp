// hexdual dual FILE [--json] [--vtu OUT]: the sheets and chords of a mesh, and how the sheets cross.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <new>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_support.h"
#include "hexdual/dual/dual_export.h"
#include "hexdual/dual/hex_dual.h"

namespace hexdual::cli {

namespace {

constexpr std::size_t max_chords_listed = 50;

const char* yes_no(bool value) { return value ? "yes" : "no"; }

std::string count_of(long long count, const char* singular, const char* plural) {
  return fmt::format("{} {}", count, count == 1 ? singular : plural);
}

std::vector<unsigned> ids_of(const std::vector<ChordId>& chords) {
  std::vector<unsigned> ids;
  ids.reserve(chords.size());
  for (const ChordId chord : chords) ids.push_back(chord.index());
  return ids;
}

template <class List>
std::vector<std::uint32_t> indices_of(const List& handles) {
  std::vector<std::uint32_t> ids;
  ids.reserve(handles.size());
  for (const auto handle : handles) ids.push_back(handle.index());
  return ids;
}

// A chord passes through a hex once per step; a self-intersecting chord passes through some hexes twice.
std::size_t distinct_hexes(const Chord& chord) {
  std::vector<std::uint32_t> ids = indices_of(chord.hexes);
  std::sort(ids.begin(), ids.end());
  return static_cast<std::size_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

// The sheet's edge with the lowest id, by which extract-sheet and dice-sheet can name the sheet.
EdgeHandle edge_naming(const Sheet& sheet) { return *std::min_element(sheet.edges.begin(), sheet.edges.end()); }

nlohmann::ordered_json sheet_json(const HexMesh& mesh, const Sheet& sheet, bool members) {
  const EdgeHandle edge = edge_naming(sheet);
  const Vec3 at = mesh.centroid(edge);
  nlohmann::ordered_json json{{"id", sheet.id.index()},
                              {"edges", sheet.edges.size()},
                              {"hexes", sheet.hexes.size()},
                              {"closed", sheet.closed()},
                              {"meets_boundary", sheet.meets_boundary},
                              {"boundary_loops", sheet.boundary_loops},
                              {"euler_characteristic", sheet.euler_characteristic},
                              {"orientable", sheet.orientable},
                              {"self_intersecting", sheet.self_intersecting},
                              {"self_touching", sheet.self_touching},
                              {"edge", edge.index()},
                              {"edge_at", {at.x(), at.y(), at.z()}}};
  if (members) {
    json["edge_ids"] = indices_of(sheet.edges);
    json["hex_ids"] = indices_of(sheet.hexes);
    json["quad_ids"] = indices_of(sheet.quads);
  }
  return json;
}

nlohmann::ordered_json chord_json(const Chord& chord, bool members) {
  nlohmann::ordered_json json{{"id", chord.id.index()},
                              {"quads", chord.quads.size()},
                              {"hexes", distinct_hexes(chord)},
                              {"passes", chord.hexes.size()},
                              {"closed", chord.closed},
                              {"self_intersecting", chord.self_intersecting},
                              {"sheets", {chord.sheets[0].index(), chord.sheets[1].index()}}};
  if (members) {
    json["quad_ids"] = indices_of(chord.quads);  // in order along the chord
    json["pass_hex_ids"] = indices_of(chord.hexes);  // pass i lies between quads i and i + 1
  }
  return json;
}

nlohmann::ordered_json dual_json(const HexMesh& mesh, const HexDual& dual, bool members) {
  nlohmann::ordered_json sheets = nlohmann::ordered_json::array();
  for (const Sheet& sheet : dual.sheets()) sheets.push_back(sheet_json(mesh, sheet, members));
  nlohmann::ordered_json chords = nlohmann::ordered_json::array();
  for (const Chord& chord : dual.chords()) chords.push_back(chord_json(chord, members));
  nlohmann::ordered_json crossings = nlohmann::ordered_json::array();
  for (const SheetCrossing& crossing : dual.crossings())
    crossings.push_back({{"sheets", {crossing.first.index(), crossing.second.index()}},
                         {"chords", ids_of(crossing.chords)}});
  return {{"sheets", dual.sheets().size()},
          {"chords", dual.chords().size()},
          {"sheet_list", std::move(sheets)},
          {"chord_list", std::move(chords)},
          {"crossings", std::move(crossings)}};
}

std::string sheet_line(const HexMesh& mesh, const Sheet& sheet) {
  const EdgeHandle edge = edge_naming(sheet);
  const Vec3 at = mesh.centroid(edge);
  return fmt::format(
      "  sheet {}: {} edges, {} hexes, closed {}, {}, euler {}, orientable {}, self-intersecting {}, "
      "self-touching {}, through edge:{} at ({}, {}, {})\n",
      sheet.id.index(), sheet.edges.size(), sheet.hexes.size(), yes_no(sheet.closed()),
      count_of(sheet.boundary_loops, "boundary loop", "boundary loops"),
      sheet.euler_characteristic, yes_no(sheet.orientable), yes_no(sheet.self_intersecting),
      yes_no(sheet.self_touching), edge.index(), at.x(), at.y(), at.z());
}

std::string chord_line(const Chord& chord) {
  const std::size_t hexes = distinct_hexes(chord);
  const std::string through = hexes == chord.hexes.size()
                                  ? count_of(static_cast<long long>(hexes), "hex", "hexes")
                                  : fmt::format("{} passes through {}", chord.hexes.size(),
                                                count_of(static_cast<long long>(hexes), "hex", "hexes"));
  return fmt::format("  chord {}: {} quads, {}, {}, self-intersecting {}, sheets {} and {}\n",
                     chord.id.index(), chord.quads.size(), through, chord.closed ? "closed" : "open",
                     yes_no(chord.self_intersecting), chord.sheets[0].index(), chord.sheets[1].index());
}

std::string chord_summary(const std::vector<Chord>& chords) {
  const auto closed = std::ranges::count_if(chords, [](const Chord& chord) { return chord.closed; });
  const auto self_intersecting = std::ranges::count_if(chords, [](const Chord& chord) { return chord.self_intersecting; });
  std::string text = fmt::format("chords: {} open, {} closed, {} self-intersecting\n",
                                 static_cast<long>(chords.size()) - closed, closed, self_intersecting);
  if (chords.size() <= max_chords_listed)
    for (const Chord& chord : chords) text += chord_line(chord);
  else
    text += fmt::format("  ({} chords: listed with --json)\n", chords.size());
  return text;
}

std::string dual_text(const std::string& input, const HexMesh& mesh, const HexDual& dual) {
  std::string text = fmt::format("{}\n{} sheets, {} chords\nsheets:\n", input, dual.sheets().size(), dual.chords().size());
  for (const Sheet& sheet : dual.sheets()) text += sheet_line(mesh, sheet);
  return text + chord_summary(dual.chords());
}

DualExportPaths export_vtu(const std::string& prefix, const HexMesh& mesh, const HexDual& dual) {
  try {
    const DeferredSignals deferred;
    return write_dual_vtu(prefix, mesh, dual);
  } catch (const std::bad_alloc&) {
    throw;  // main() reports it
  } catch (const std::exception& error) {
    throw CliError(exit_bad_input, error.what());
  }
}

std::string written_text(const DualExportPaths& paths) {
  return fmt::format("wrote {}, {}, {}\n", paths.mesh.string(), paths.sheets.string(), paths.chords.string());
}

}  // namespace

void add_dual_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "dual", "extract the dual: sheets (each with an edge that names it for extract-sheet and dice-sheet), "
              "chords and the sheets' crossings");
  auto input = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto vtu = std::make_shared<std::string>();
  command->add_option("FILE", *input, "mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  command->add_flag("--json", *json, "print the dual as JSON");
  auto members = std::make_shared<bool>(false);
  command->add_flag("--members", *members,
                    "with --json: each sheet's edge, hex and quad ids, each chord's quad and hex ids in order")
      ->needs("--json");
  command->add_option("--vtu", *vtu, "write OUT.vtu, OUT_sheets.vtu and OUT_chords.vtu for ParaView")
      ->check(CLI::Validator([](const std::string& prefix) { return prefix.empty() ? "give a file name" : ""; },
                             "OUT"));
  command->callback([&options, &exit_code, input, json, members, vtu] {
    // The three files are checked before any is written, so that a bad one leaves none behind.
    if (!vtu->empty())
      for (const char* suffix : {".vtu", "_sheets.vtu", "_chords.vtu"}) check_output_path(*vtu + suffix, "--vtu");
    const ReadResult read = load_mesh(*input, options);
    const HexDual dual = HexDual::build(read.mesh.topology());
    if (*json)
      fmt::print("{}\n", json_text(dual_json(read.mesh, dual, *members)));
    else
      say(options, dual_text(*input, read.mesh, dual));
    if (!vtu->empty()) {
      const std::string written = written_text(export_vtu(*vtu, read.mesh, dual));
      // With --json, stdout stays pure JSON: the written files are named on stderr.
      if (!*json)
        say(options, written);
      else if (!options.quiet)
        print_stderr("{}", written);
    }
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
