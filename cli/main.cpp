// hexdual: command-line front end (subcommands are added per layer).
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"hexdual: local topological modification of all-hex meshes through their dual"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
