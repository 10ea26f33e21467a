// hexdual compose A B [--max-depth N] [--ops ap,fs,oc,oc-patch] [--json] [-o SCRIPT]: the shortest sequence
// of dual operations turning A into B with the boundary fixed (search/composition_search.h).
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/search/canonical_form.h"
#include "hexdual/search/composition_search.h"

namespace hexdual::cli {

namespace {

std::string script_text(const std::string& a, const std::string& b, const CompositionResult& result) {
  std::string text = fmt::format("# {} -> {}: {} operations found by hexdual compose; ids valid on {} as read\n", a,
                                 b, result.moves.size(), a);
  for (const Move& move : result.moves) text += fmt::format("{:<40} # {}\n", script_line(move), move_name(move));
  return text;
}

nlohmann::json json_of(const CompositionResult& result, const CompositionSearchOptions& search) {
  nlohmann::json out;
  out["found"] = result.found;
  out["max_depth"] = search.max_depth;
  out["ops"] = search.operations.to_string();
  if (result.found) {
    out["length"] = result.moves.size();
    out["operations"] = nlohmann::json::array();
    for (const Move& move : result.moves)
      out["operations"].push_back({{"script", script_line(move)}, {"name", move_name(move)}, {"handles", move.handles}});
  } else {
    out["exhausted_depth"] = result.exhausted_depth;
  }
  out["states"] = {{"forward", result.forward_states}, {"backward", result.backward_states}};
  out["moves_applied"] = result.moves_applied;
  out["pruned_by_counts"] = result.pruned;
  out["seconds"] = result.seconds;
  return out;
}

}  // namespace

void add_compose_command(CLI::App& app, const GlobalOptions& options, int& exit_code) {
  auto* command = app.add_subcommand(
      "compose", "search the shortest sequence of AP, FS, OC (and inverses) turning A into B, boundary fixed");
  auto first = std::make_shared<std::string>();
  auto second = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto ops = std::make_shared<std::string>("ap,fs,oc");
  auto max_depth = std::make_shared<int>(8);
  auto json = std::make_shared<bool>(false);
  auto max_states = std::make_shared<std::size_t>(3'000'000);
  command->add_option("A", *first, "the mesh to start from")->required();
  command->add_option("B", *second, "the mesh to reach (same boundary as A)")->required();
  command->add_option("--max-depth", *max_depth, "longest sequence searched (exhaustive to this depth)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  command->add_option("--ops", *ops, "operations to use: a comma list of ap, fs, oc, oc-patch")->capture_default_str();
  command->add_flag("--json", *json, "print the result as JSON");
  command->add_option("-o,--output", *output, "write the sequence as an `hexdual apply --script` file");
  command
      ->add_option("--max-states", *max_states,
                   "give up beyond this many states, with exit 5 (no answer either way): a memory guard")
      ->capture_default_str();
  auto tolerance = std::make_shared<double>(1e-9);
  command->add_option("--tolerance", *tolerance, "how near two boundary positions must be to match")
      ->check(finite_positive_number())
      ->capture_default_str();
  command->callback([&options, &exit_code, first, second, output, ops, max_depth, json, max_states, tolerance] {
    CompositionSearchOptions search;
    try {
      search.operations = OperationSet::parse(*ops);
    } catch (const std::invalid_argument& error) {
      throw CliError(exit_bad_input, std::string("--ops: ") + error.what());
    }
    if (!output->empty()) {  // before the search, which can take long
      check_text_output_path(*output, "-o");
      check_not_an_input(*output, {*first, *second}, "-o");
    }
    search.max_depth = *max_depth;
    search.max_states = *max_states;
    const ReadResult a = load_mesh(*first, options);
    const ReadResult b = load_mesh(*second, options);
    // The search compares states by a canonical form, which needs every vertex, edge and quad on a hex.
    for (const auto& [path, read] : {std::pair{first, &a}, std::pair{second, &b}}) {
      try {
        (void)canonical_form(read->mesh.topology());
      } catch (const std::invalid_argument& error) {
        std::string what = error.what();
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        throw CliError(exit_failed, fmt::format("{}: compose needs every vertex, edge and quad on a hex: {}", *path, what));
      }
    }
    search.tolerance = *tolerance;
    if (const std::string problem = boundary_pairing_problem(a.mesh, b.mesh, search.tolerance, *first, *second);
        !problem.empty())
      throw CliError(exit_failed, fmt::format("{} and {} do not have the same boundary (their boundary vertices must "
                                              "pair one to one by position): {}",
                                              *first, *second, problem));
    CompositionResult result;
    {
      TerminalProgress progress(options, "compose");
      const ProgressCallback show = progress.callback();
      if (show) search.progress = [&show](const SearchProgress& p) { show(p.fraction); };
      try {
        result = find_composition(a.mesh, b.mesh, search);
      } catch (const std::length_error& error) {
        // Neither yes nor no: its own exit code, and under --json an answer that says so.
        const std::string message =
            std::string(error.what()) + ": lower --max-depth, narrow --ops or raise --max-states";
        if (*json) {
          fmt::print("{}\n", json_text({{"found", nullptr},
                                         {"stopped", "max-states"},
                                         {"message", message},
                                         {"max_depth", search.max_depth},
                                         {"max_states", search.max_states},
                                         {"ops", search.operations.to_string()}}));
          check_stdout_written();
        }
        throw CliError(exit_search_limit, message);
      }
    }
    if (*json) {
      fmt::print("{}\n", json_text(json_of(result, search)));
    } else if (result.found) {
      say(options, fmt::format("{} {} into {} (boundary fixed; {} + {} states, {:.1f} s):\n",
                               counted(result.moves.size(), "operation turns", "operations turn"), *first, *second, result.forward_states, result.backward_states,
                               result.seconds));
      for (std::size_t i = 0; i < result.moves.size(); ++i)
        say(options, fmt::format("  {}. {:<36} # {}\n", i + 1, script_line(result.moves[i]), move_name(result.moves[i])));
    } else {
      say(options, fmt::format("no sequence of {} or fewer operations from {{{}}} turns {} into {} ({} + {} states, "
                               "{:.1f} s)\n",
                               result.exhausted_depth, search.operations.to_string(), *first, *second,
                               result.forward_states, result.backward_states, result.seconds));
    }
    // No operation is written too, as comments only, so that an older script at the path is not taken for
    // this answer.
    if (result.found && !output->empty()) save_text(*output, script_text(*first, *second, result));
    if (result.found && result.moves.empty() && !output->empty())
      print_stderr("hexdual: warning: {} and {} are already isomorphic with the boundary fixed: {} holds no "
                   "operation (apply refuses it: there is nothing to do)\n",
                   *first, *second, *output);
    exit_code = result.found ? exit_ok : exit_failed;
  });
}

}  // namespace hexdual::cli
