// hexdual sheet-diagram FILE --sheet N -o OUT.svg [--dot] | hexdual sheet-diagram FILE --all -o FOLDER [--dot]
#include <fmt/core.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "cli_support.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/dual/sheet_diagram.h"
#include "hexdual/dual/sheet_diagram_svg.h"
#include "hexdual/io/mesh_io.h"

namespace hexdual::cli {

namespace {

struct SheetDiagramRequest {
  std::string input;
  long long sheet = -1;
  bool all = false;
  std::string output;
  bool dot = false;
};

bool has_dot_extension(const std::filesystem::path& path) { return path.extension() == ".dot"; }

bool names_a_mesh_format(const std::filesystem::path& path) {
  try {
    (void)format_for_path(path);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

std::string drawing_of(const SheetDiagram& diagram, bool dot) {
  return dot ? sheet_diagram_dot(diagram) : sheet_diagram_svg(diagram);
}

SheetId checked_sheet_id(long long requested, const HexDual& dual) {
  const auto count = static_cast<long long>(dual.sheets().size());
  // As for an entity an operation names: exit 1.
  if (count == 0) throw CliError(exit_failed, "the mesh has no sheets");
  if (requested < 0 || requested >= count)
    throw CliError(exit_failed,
                   fmt::format("sheet {} does not exist: valid sheet ids are 0 to {}", requested, count - 1));
  return SheetId(static_cast<SheetId::index_type>(requested));
}

void write_one_sheet(const SheetDiagramRequest& request, const HexTopology& topology, const HexDual& dual,
                     const GlobalOptions& options) {
  const SheetId sheet = checked_sheet_id(request.sheet, dual);
  const bool dot = request.dot || has_dot_extension(request.output);
  const std::string extension = std::filesystem::path(request.output).extension().string();
  if (!request.dot && extension != ".svg" && extension != ".dot")  // e.g. .png: not what would be written
    throw CliError(exit_bad_input, fmt::format("{}: sheet diagrams are written as SVG (.svg) or DOT (.dot, or --dot)",
                                               request.output));
  if (request.dot && (extension == ".svg" || names_a_mesh_format(request.output)))
    throw CliError(exit_bad_input, fmt::format("{}: --dot writes DOT text, which is no SVG or mesh: name the file .dot",
                                               request.output));
  check_text_output_path(request.output, "-o");
  check_not_an_input(request.output, {request.input}, "-o");
  const SheetDiagram diagram = build_sheet_diagram(topology, dual, sheet);
  save_text(request.output, drawing_of(diagram, dot));
  say(options, fmt::format("wrote {} ({})\n", request.output, sheet_diagram_title(diagram)));
}

void create_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw CliError(exit_bad_input, folder.string() + ": cannot create the folder: " + error.message());
}

void write_every_sheet(const SheetDiagramRequest& request, const HexTopology& topology, const HexDual& dual,
                       const GlobalOptions& options) {
  const std::filesystem::path folder = request.output;
  create_folder(folder);
  const char* extension = request.dot ? "dot" : "svg";
  const std::vector<SheetDiagram> diagrams = build_sheet_diagrams(topology, dual);
  const auto path_of = [&](const SheetDiagram& diagram) {
    return folder / fmt::format("sheet_{}.{}", diagram.sheet.index(), extension);
  };
  // All the diagrams or, when one cannot be written, none.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const SheetDiagram& diagram : diagrams) files.emplace_back(path_of(diagram), drawing_of(diagram, request.dot));
  save_texts(files);
  for (const SheetDiagram& diagram : diagrams)
    say(options, fmt::format("wrote {} ({})\n", path_of(diagram).string(), sheet_diagram_title(diagram)));
  say(options, fmt::format("{} sheet diagrams in {}\n", dual.sheets().size(), folder.string()));
}

}  // namespace

void add_sheet_diagram_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand("sheet-diagram", "draw a sheet of the dual as a planar diagram (SVG or DOT)");
  auto request = std::make_shared<SheetDiagramRequest>();
  command->add_option("FILE", request->input, "mesh (.mesh .vtk .msh .inp .ovm .exo/.e/.ex2/.g)")->required();
  auto* sheet = command->add_option("--sheet", request->sheet, "the sheet id (as hexdual dual lists them)");
  auto* all = command->add_flag("--all", request->all, "every sheet, into FOLDER/sheet_<id>.svg");
  sheet->excludes(all);
  command->add_option("-o,--output", request->output, "output file (--sheet) or folder (--all)")->required();
  command->add_flag("--dot", request->dot, "Graphviz DOT instead of SVG (implied by a .dot output with --sheet)");
  command->callback([&options, &exit_code, request, sheet] {
    if (sheet->count() == 0 && !request->all) throw CliError(exit_bad_input, "sheet-diagram needs --sheet N or --all");
    const ReadResult read = load_mesh(request->input, options);
    const HexTopology& topology = read.mesh.topology();
    const HexDual dual = HexDual::build(topology);
    if (request->all)
      write_every_sheet(*request, topology, dual, options);
    else
      write_one_sheet(*request, topology, dual, options);
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
