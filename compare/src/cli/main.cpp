// The rampart command line (docs/user-guide.md): subcommands over the
// library modules (one file each, commands.hpp), exit codes 0 / 1 / 2
// (invalid input) / 3 (failed solve).
#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/core/output.hpp"

namespace {

using namespace rampart::cli;

// In the order `rampart --help` lists them.
std::vector<Command> add_commands(CLI::App& app) {
  std::vector<Command> commands;
  commands.push_back(add_run_command(app));
  commands.push_back(add_pack_command(app));
  commands.push_back(add_compare_command(app));
  commands.push_back(add_sweep_command(app));
  CLI::App* bench = add_group(app, "bench", "measurements of rampart itself");
  commands.push_back(add_tradeoff_command(*bench));
  CLI::App* dem = add_group(app, "dem", "discrete element scenes (Box2D)");
  commands.push_back(add_dem_wall_command(*dem));
  commands.push_back(add_dem_biaxial_command(*dem));
  commands.push_back(add_biaxial_study_command(*dem));
  commands.push_back(add_theory_command(app));
  CLI::App* dlo = add_group(
      app, "dlo", "limit analysis by discontinuity layout optimisation");
  commands.push_back(add_dlo_wall_command(*dlo));
  commands.push_back(add_dlo_blocks_command(*dlo));
  commands.push_back(add_dlo_footing_command(*dlo));
  return commands;
}

// The command's exit code: 0, or the one its exception maps to.
int run(const Command& c) {
  try {
    c.run();
    return 0;
  } catch (const std::exception& e) {
    return report_failure(e, c.out_dir());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rampart: granular backfill behind retaining walls, by DEM, limit "
      "analysis and theory"};
  app.set_version_flag("--version",
                       std::string("rampart ") + rampart::kVersion);
  app.require_subcommand(1);
  const std::vector<Command> commands = add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are invalid input too (exit 2); --help and --version exit 0.
    const int code = app.exit(e);
    return code == 0
               ? 0
               : static_cast<int>(rampart::compare::ExitCode::kInvalidInput);
  }
  for (const Command& c : commands)
    if (*c.app) return run(c);
  return static_cast<int>(rampart::compare::ExitCode::kFailure);
}
