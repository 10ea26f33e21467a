// hexdual flip: Bern's flips, each run as its recipe of dual operations (data/flips/), where the flip's
// configuration occurs in a mesh; --list shows where they occur; --recipe-of prints a recipe.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/flip/flip_recipe.h"
#include "hexdual/flip/recipe_state.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/dual/sheet_diagram.h"
#include "hexdual/dual/sheet_diagram_svg.h"
#include "hexdual/flip/reverse_flip_recipe.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "smooth_support.h"

namespace hexdual::cli {

namespace {

struct FlipArguments {
  std::string input, output, from, recipe_file, recipe_of, reverse_of, script_to_recipe, steps_folder;
  std::vector<std::string> at;
  bool list = false, json = false;
  bool smooth = false;
  SmoothCliOptions smoothing;
};

// The two sides of a 4-4 flip are the same configuration: list it once, under the first name.
bool listed_under_other_name(const std::string& side) { return side == "11b" || side == "00b"; }

nlohmann::json place_json(const HexMesh& mesh, const FlipPlace& place) {
  nlohmann::json hexes = nlohmann::json::array(), centroids = nlohmann::json::array();
  for (HexHandle h : place.hexes) {
    hexes.push_back(h.index());
    const Vec3 c = mesh.centroid(h);
    centroids.push_back({c.x(), c.y(), c.z()});
  }
  nlohmann::json j{{"flip", place.side}, {"hexes", hexes}, {"centroids", centroids}};
  if (place.side == "11a" || place.side == "00a") j["also"] = std::string(bern_flip_other_side(place.side));
  return j;
}

std::string place_text(const HexMesh& mesh, const FlipPlace& place) {
  std::string text = fmt::format("{:>4}  hexes", place.side);
  for (HexHandle h : place.hexes) text += fmt::format(" {}", h.index());
  const Vec3 c = mesh.centroid(place.hexes.front());
  // + 0.0 prints a zero coordinate as 0, never -0
  return text + fmt::format("  (hex {} at {:g},{:g},{:g})", place.hexes.front().index(), c.x() + 0.0, c.y() + 0.0,
                            c.z() + 0.0);
}

// The places and refused places of each side (without the second name of a 4-4 flip's configuration
// unless `sides` is one side), with one progress line for them all.
std::vector<std::pair<std::string, FlipPlaces>> search_every_side(const HexMesh& mesh,
                                                                  const std::vector<std::string>& sides,
                                                                  bool skip_second_names, const GlobalOptions& options) {
  std::vector<std::pair<std::string, FlipPlaces>> found;
  TerminalProgress progress(options, "finding flip places");
  const ProgressCallback callback = progress.callback();
  for (std::size_t s = 0; s < sides.size(); ++s) {
    if (skip_second_names && listed_under_other_name(sides[s])) continue;
    ProgressCallback of_all_sides;
    if (callback)
      of_all_sides = [&, s](double fraction) {
        callback((static_cast<double>(s) + fraction) / static_cast<double>(sides.size()));
      };
    found.emplace_back(sides[s], find_flip_places_and_refusals(mesh, sides[s], {}, of_all_sides));
  }
  return found;
}

void list_places(const HexMesh& mesh, const FlipArguments& args, const GlobalOptions& options) {
  nlohmann::json places = nlohmann::json::array(), refused = nlohmann::json::array();
  nlohmann::json counts = nlohmann::json::object(), refused_counts = nlohmann::json::object();
  std::string text, refused_text;
  std::vector<std::string> sides = bern_flip_side_names();
  if (!args.from.empty()) {
    if (std::find(sides.begin(), sides.end(), args.from) == sides.end()) {
      std::string names;
      for (const std::string& side : sides) names += " " + side;
      throw CliError(exit_bad_input, fmt::format("--from {}: not a side of a flip (one of{})", args.from, names));
    }
    sides = {args.from};  // --list --from SIDE: only that side's places
  }
  for (const auto& [side, found] : search_every_side(mesh, sides, args.from.empty(), options)) {
    counts[side] = found.places.size();
    refused_counts[side] = found.refused.size();
    for (const FlipPlace& place : found.places) {
      if (args.json) places.push_back(place_json(mesh, place));
      else text += place_text(mesh, place) + "\n";
    }
    for (const RefusedFlipPlace& r : found.refused) {
      if (args.json) {
        nlohmann::json j = place_json(mesh, r.place);
        j["reason"] = r.reason;
        refused.push_back(std::move(j));
      } else if (!args.from.empty()) {
        refused_text += place_text(mesh, r.place) + "\n        refused: " + r.reason + "\n";
      }
    }
  }
  if (args.json) {
    fmt::print("{}\n", json_text(nlohmann::json{
                           {"places", places}, {"counts", counts}, {"refused", refused}, {"refused_counts", refused_counts}}));
    return;
  }
  say(options, text + refused_text);
  std::string summary = "places:";
  for (const auto& [side, n] : counts.items()) summary += fmt::format(" {} {}", side, n.get<std::size_t>());
  std::size_t total_refused = 0;
  for (const auto& [side, n] : refused_counts.items()) total_refused += n.get<std::size_t>();
  if (total_refused > 0) {
    summary += "; refused where the configuration occurs but its surroundings do not allow the flip:";
    for (const auto& [side, n] : refused_counts.items())
      if (n.get<std::size_t>() > 0) summary += fmt::format(" {} {}", side, n.get<std::size_t>());
    if (args.from.empty()) summary += " (--from SIDE lists them with the reason)";
  }
  if (args.from.empty())
    summary += " (11a and 00a include 11b and 00b: the two sides of a 4-4 flip are one configuration)";
  say(options, summary + "\n");
}

// The text of a recipe or script file; refuses a folder and an empty file by name.
std::string read_text_file(const std::string& path, const char* what) {
  if (std::filesystem::is_directory(path)) throw CliError(exit_bad_input, fmt::format("{}: is a folder, not {}", path, what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CliError(exit_bad_input, path + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().find_first_not_of(" \t\r\n") == std::string::npos)
    throw CliError(exit_bad_input, fmt::format("{}: is empty, not {}", path, what));
  return text.str();
}

FlipRecipe read_recipe(const std::string& path) {
  const std::string text = read_text_file(path, "a recipe");
  try {
    return parse_flip_recipe(text);
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, located_error(path, error));
  }
}

FlipRecipe recipe_for(const FlipArguments& args) {
  if (!args.recipe_file.empty()) {
    FlipRecipe recipe = read_recipe(args.recipe_file);
    if (recipe.from != args.from)
      throw CliError(exit_bad_input, fmt::format("{}: the recipe starts from {}, not --from {}", args.recipe_file,
                                                 recipe.from, args.from));
    return recipe;
  }
  std::optional<FlipRecipe> recipe = builtin_flip_recipe(args.from);
  if (!recipe)
    throw CliError(exit_failed, fmt::format("flip {}: no composition of AP, OC and FS is known for this flip "
                                            "(docs/flips.md says what the search shows); give one with --recipe",
                                            args.from));
  return *recipe;
}

std::vector<HexHandle> selected_hexes(const HexMesh& mesh, const std::vector<std::string>& at, const ReadReport& read) {
  std::vector<HexHandle> hexes;
  for (const std::string& text : at) {
    EntitySelector selector;
    try {
      selector = parse_selector(text);
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, fmt::format("--at {}: {}", text, error.what()));
    }
    if (selector.kind != EntityKind::hex)
      throw CliError(exit_bad_input, fmt::format("--at {}: name a hex (hex:ID, hex@x,y,z or hex#NUMBER)", text));
    std::vector<std::uint32_t> ids;
    try {
      selector = resolve_file_number(mesh, selector, read.vertex_numbers, read.hex_numbers);
      warn_if_point_is_far(mesh, selector, "--at");
      ids = select_entities(mesh, selector);
    } catch (const OperationError& error) {
      throw CliError(exit_failed, fmt::format("--at {}: {}", text, error.what()));
    }
    if (ids.size() != 1) {
      std::string list;
      for (std::uint32_t id : ids) list += fmt::format(" hex:{}", id);
      throw CliError(exit_failed, fmt::format("--at {}: {} hexes are equally near:{}", text, ids.size(), list));
    }
    hexes.push_back(HexHandle(ids[0]));
  }
  return hexes;
}

void run_flip(const FlipArguments& args, const GlobalOptions& options) {
  if (args.output.empty()) throw CliError(exit_bad_input, "flip: give -o OUT (or --list)");
  try {
    (void)bern_flip_other_side(args.from);
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, fmt::format("--from: {}", error.what()));
  }
  check_output_path(args.output, "-o");
  const FlipRecipe recipe = recipe_for(args);
  ReadResult read = load_mesh(args.input, options);
  warn_about_read_findings(args.input, read);
  HexMesh& mesh = read.mesh;
  const std::vector<HexHandle> at = selected_hexes(mesh, args.at, read.report);
  const FlipPlaces found = find_flip_places_and_refusals(mesh, args.from, at);
  const std::vector<FlipPlace>& places = found.places;
  if (places.size() != 1) {
    const std::string where = at.empty() ? "" : " at the hexes given by --at";
    std::string text;
    if (places.empty() && !found.refused.empty()) {
      // The configuration is there; the flip is not allowed there: say why rather than "does not occur".
      text = fmt::format("the configuration of side {} occurs{}, but its surroundings do not allow the flip:",
                         args.from, where);
      for (std::size_t i = 0; i < found.refused.size() && i < 20; ++i)
        text += "\n  " + place_text(mesh, found.refused[i].place) + ": " + found.refused[i].reason;
      if (found.refused.size() > 20) text += fmt::format("\n  ... and {} more", found.refused.size() - 20);
    } else {
      text = places.empty() ? fmt::format("the configuration of side {} does not occur{}", args.from, where)
                            : fmt::format("the configuration of side {} occurs {} times{}; name one with --at:",
                                          args.from, places.size(), at.empty() ? "" : " at the hexes given");
      for (std::size_t i = 0; i < places.size() && i < 20; ++i) text += "\n  " + place_text(mesh, places[i]);
      if (places.size() > 20) text += fmt::format("\n  ... and {} more", places.size() - 20);
    }
    throw CliError(exit_failed, fmt::format("flip {}: {}", args.input, text));
  }
  FlipResult result;
  try {
    result = apply_flip(mesh, places.front(), recipe);
  } catch (const OperationError& error) {
    throw CliError(exit_failed, fmt::format("flip {}: {}", args.from, error.what()));
  }
  for (std::size_t i = 0; i < result.steps.size(); ++i)
    say(options, fmt::format("step {}: {}   ({})\n", i + 1, format_recipe_step(recipe.steps[i]), result.steps[i]));
  warn_about_lost_quad_labels(result.change, "flip " + args.from);
  if (args.smooth) say(options, smooth_report_text(smooth_mesh(mesh, result.hexes, false, args.smoothing, options)));
  WriteOptions write_options = keeping_file_numbers(read.report, args.input);
  carry_numbers_to_successors(write_options.hex_numbers, result.change.replaced_hexes);
  save_mesh(args.output, mesh, options, write_options);
  warn_if_hexes_are_invalid(mesh, args.output, args.smooth);
  // The two sides of a 4-4 flip are one configuration: which of them the place is, only the boundary tells.
  const bool four_four = args.from.starts_with("11") || args.from.starts_with("00");
  const std::string what = four_four ? fmt::format("the ({},{}) configuration into its other side", args.from[0], args.from[1])
                                     : fmt::format("{} into {}", args.from, bern_flip_other_side(args.from));
  say(options, fmt::format("flipped {}: {} replaced by {}; wrote {} ({})\n", what, counted(result.change.deleted_hexes.size(), "hex", "hexes"),
                           result.hexes.size(), args.output, counted(mesh.topology().num_hexes(), "hex", "hexes")));
}

// The recipe's states on its side, one by one: DIR/step_K.ovm, the sheet diagrams of each in
// DIR/step_K_sheets/, and DIR/steps.md saying what each step did.
void write_recipe_steps(const FlipRecipe& recipe, const std::filesystem::path& folder, const GlobalOptions& options) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw CliError(exit_bad_input, folder.string() + ": cannot create the folder: " + error.message());
  RecipeState state(recipe.from);
  std::string index = fmt::format("# The recipe from side {}, step by step\n\n", recipe.from);
  for (std::size_t k = 0; k <= recipe.steps.size(); ++k) {
    if (k > 0) (void)state.apply(recipe.steps[k - 1]);
    const HexTopology& t = state.mesh().topology();
    const std::string name = fmt::format("step_{}", k);
    save_mesh(folder / (name + ".ovm"), state.mesh(), GlobalOptions{true});
    const std::filesystem::path sheets = folder / (name + "_sheets");
    std::filesystem::create_directories(sheets, error);
    const HexDual dual = HexDual::build(t);
    for (const SheetDiagram& diagram : build_sheet_diagrams(t, dual)) {
      save_text(sheets / fmt::format("sheet_{}.svg", diagram.sheet.index()), sheet_diagram_svg(diagram));
    }
    index += fmt::format("{}. {}: {} vertices, {} edges, {} quads, {} hexes, {} sheets ({}.ovm, {}_sheets/)\n", k,
                         k == 0 ? "the side" : format_recipe_step(recipe.steps[k - 1]), t.num_vertices(),
                         t.num_edges(), t.num_quads(), t.num_hexes(), dual.sheets().size(), name, name);
  }
  save_text(folder / "steps.md", index);
  say(options, fmt::format("wrote {} states and their sheet diagrams to {}\n", recipe.steps.size() + 1, folder.string()));
}

// An apply script with ids (as `hexdual compose` prints it) for the side as generated, as a recipe.
FlipRecipe recipe_from_script(const std::string& path, const std::string& side) {
  const std::string text = read_text_file(path, "a script");
  std::vector<OperationCall> calls;
  try {
    (void)bern_flip_other_side(side);
    calls = parse_script(text);
  } catch (const std::invalid_argument& error) {
    throw CliError(exit_bad_input, located_error(path, error));
  }
  RecipeState state(side);
  FlipRecipe recipe;
  recipe.from = side;
  recipe.comment = "Written from " + std::filesystem::path(path).filename().string() + " by hexdual flip --script-to-recipe.\n";
  for (const OperationCall& call : calls) {
    try {
      RecipeStep step = state.describe(call);
      (void)state.apply(step);
      recipe.steps.push_back(std::move(step));
    } catch (const OperationError& error) {
      throw CliError(exit_failed, fmt::format("{}:{}: {}", path, call.line, error.what()));
    }
  }
  return recipe;
}

}  // namespace

void add_flip_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "flip", "Bern's flips as compositions of the dual operations: apply one, --list where they occur, or print "
              "a recipe");
  auto args = std::make_shared<FlipArguments>();
  auto* input_option = command->add_option("IN", args->input, "input mesh");
  command->add_option("--from", args->from,
                      "the side to flip: 30 03 20 02 10 01 21 12 11a 11b 00a 00b (30 turns one hex into 7)");
  auto* at_option = command->add_option("--at", args->at, "a hex of the configuration: hex:ID, hex@x,y,z or hex#N (the file's element N) (repeatable)");
  auto* output_option = command->add_option("-o,--output", args->output, "output mesh");
  auto* recipe_option = command->add_option("--recipe", args->recipe_file, "a recipe file to use instead of the built-in one");
  auto* smooth_flag = command->add_flag("--smooth", args->smooth, "after the flip, untangle and smooth around the new side");
  add_smooth_options(*command, args->smoothing, "with --smooth", smooth_flag);
  auto* list_flag = command->add_flag(
      "--list", args->list, "list every place where some flip's configuration occurs (with --from: that side's)");
  list_flag->excludes(at_option)->excludes(output_option)->excludes(recipe_option)->excludes(smooth_flag);
  command->add_flag("--json", args->json, "with --list: print JSON")->needs(list_flag);
  auto* recipe_of_option =
      command->add_option("--recipe-of", args->recipe_of, "print the built-in recipe that starts from this side");
  command
      ->add_option("--steps", args->steps_folder,
                   "with --recipe-of: write each state of the recipe on its side (.ovm) and its sheet diagrams "
                   "into this folder")
      ->needs(recipe_of_option);
  auto* reverse_option = command->add_option("--reverse-recipe", args->reverse_of,
                                             "print the recipe for the way back, derived from the recipe in this file");
  auto* script_option = command->add_option(
      "--script-to-recipe", args->script_to_recipe,
      "print, as a recipe for side --from, an apply script with ids (as hexdual compose writes it for the side as "
      "hexdual generate flip makes it)");
  // The recipe modes read no mesh and write none: a mesh, a place or an output given with them would be
  // ignored, so they are refused.
  for (CLI::Option* recipe_mode : {recipe_of_option, reverse_option, script_option}) {
    for (CLI::Option* flip_only : {input_option, at_option, output_option, recipe_option, smooth_flag, list_flag})
      recipe_mode->excludes(flip_only);
  }
  recipe_of_option->excludes(reverse_option)->excludes(script_option);
  reverse_option->excludes(script_option);
  command->callback([&options, &exit_code, args] {
    if (!args->script_to_recipe.empty()) {
      if (args->from.empty()) throw CliError(exit_bad_input, "--script-to-recipe: give --from SIDE");
      fmt::print("{}", format_flip_recipe(recipe_from_script(args->script_to_recipe, args->from)));
    } else if (!args->recipe_of.empty()) {
      std::optional<FlipRecipe> recipe;
      try {
        recipe = builtin_flip_recipe(args->recipe_of);
      } catch (const std::invalid_argument& error) {
        throw CliError(exit_bad_input, fmt::format("--recipe-of: {}", error.what()));
      }
      if (!recipe) throw CliError(exit_failed, fmt::format("no recipe is known for side {}", args->recipe_of));
      if (args->steps_folder.empty()) fmt::print("{}", format_flip_recipe(*recipe));
      else write_recipe_steps(*recipe, args->steps_folder, options);
    } else if (!args->reverse_of.empty()) {
      try {
        fmt::print("{}", format_flip_recipe(reverse_flip_recipe(read_recipe(args->reverse_of))));
      } catch (const OperationError& error) {
        throw CliError(exit_failed, fmt::format("{}: {}", args->reverse_of, error.what()));
      }
    } else if (args->input.empty()) {
      throw CliError(exit_bad_input, "flip: give IN (or --recipe-of / --reverse-recipe)");
    } else if (args->list) {
      list_places(load_mesh(args->input, options).mesh, *args, options);
    } else {
      if (args->from.empty()) throw CliError(exit_bad_input, "flip: give --from SIDE (or --list)");
      run_flip(*args, options);
    }
    exit_code = exit_ok;
  });
}

}  // namespace hexdual::cli
