// hexdual: the command-line front end. Each subcommand lives in its own file and registers itself here.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <new>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include "cli_support.h"

namespace {

// Fills whichever of stdin, stdout and stderr the caller closed (`2>&-`), so that no file the run opens
// takes their place and receives its messages: stdin with /dev/null, stdout and stderr with the root folder,
// read-only, so that what is printed to them still fails (output that did not arrive is an error), even
// through -o /dev/stdout, which cannot reopen a folder for writing.
void open_closed_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd)
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF)
      (void)::open(fd == 0 ? "/dev/null" : "/", fd == 0 ? O_RDONLY : O_RDONLY | O_DIRECTORY);
}

// Prints an error on stderr without throwing: fmt::print throws when stderr cannot be written.
void print_error(std::string_view text) noexcept { (void)std::fwrite(text.data(), 1, text.size(), stderr); }

}  // namespace

int main(int argc, char** argv) {
  using namespace hexdual::cli;
  open_closed_standard_streams();
  CLI::App app{"hexdual: local topological modification of all-hexahedral meshes through their dual"};
  app.footer(exit_codes_help);
  app.require_subcommand(1);
  app.set_version_flag("--version", "hexdual " HEXDUAL_VERSION);
  GlobalOptions options;
  app.add_flag("-q,--quiet", options.quiet,
               "no progress and no text reports (validate -q answers by its exit code alone); errors, warnings and "
               "--json output still print. Before or after the command");
  app.fallthrough();  // `hexdual validate -q FILE` as well as `hexdual -q validate FILE`
  int exit_code = exit_ok;
  add_info_command(app, options, exit_code);
  add_validate_command(app, options, exit_code);
  add_convert_command(app, options, exit_code);
  add_generate_command(app, options, exit_code);
  add_dual_command(app, options, exit_code);
  add_sheet_diagram_command(app, options, exit_code);
  add_apply_command(app, options, exit_code);
  add_compare_command(app, options, exit_code);
  add_quality_command(app, options, exit_code);
  add_flip_command(app, options, exit_code);
  add_smooth_command(app, options, exit_code);
  add_compose_command(app, options, exit_code);
  add_refine_command(app, options, exit_code);
  const auto is_command = [&app](const std::string& name) {
    const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
    return std::any_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->get_name() == name; });
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    print_stderr("hexdual: unknown command '{}'\nSee 'hexdual --help' for the commands.\n", argv[1]);
    return exit_bad_input;
  }
  try {
    app.parse(argc, argv);
    check_stdout_written();
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    print_error(fmt::format("hexdual: {}\nSee 'hexdual --help' and 'hexdual COMMAND --help'.\n", error.what()));
    return exit_bad_input;
  } catch (const CliError& error) {
    print_error(fmt::format("hexdual: {}\n", error.what()));
    return error.code();
  } catch (const std::bad_alloc&) {
    print_error("hexdual: out of memory\n");
    return exit_out_of_memory;
  } catch (const std::system_error& error) {
    // fmt::print throws this when stdout cannot take what is printed (a full disk).
    if (std::ferror(stdout) != 0) {
      print_error(fmt::format("hexdual: cannot write to standard output: {}\n", error.code().message()));
      return exit_bad_input;
    }
    print_error(fmt::format("hexdual: internal error: {}\n", error.what()));
    return exit_internal;
  } catch (const std::exception& error) {
    print_error(fmt::format("hexdual: internal error: {}\n", error.what()));
    return exit_internal;
  }
  return exit_code;
}
