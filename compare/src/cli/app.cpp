#include "cli/app.hpp"

#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/suggest.hpp"
#include "cli/supervisor.hpp"
#include "cli/version_text.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::cli {
namespace {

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
  CLI::App* case_group = add_group(app, "case", "case files");
  commands.push_back(add_case_keys_command(*case_group));
  CLI::App* dlo = add_group(
      app, "dlo", "limit analysis by discontinuity layout optimisation");
  commands.push_back(add_dlo_wall_command(*dlo));
  commands.push_back(add_dlo_blocks_command(*dlo));
  commands.push_back(add_dlo_footing_command(*dlo));
  commands.push_back(add_completion_command(app));
  commands.push_back(add_man_command(app));
  return commands;
}

}  // namespace

Cli::Cli()
    : app_{
          "rampart: granular backfill behind retaining walls, by DEM, limit "
          "analysis and theory"} {
  app_.set_version_flag("--version", std::function<std::string()>(version_text),
                        "the release, the commit and build, and the versions "
                        "of Box2D, CGAL, SuiteSparse, GLPK and Ipopt");
  app_.require_subcommand(1);
  // --quiet anywhere on the line: the subcommands pass it up.
  app_.add_flag_callback(
      "-q,--quiet", [] { rampart::compare::set_quiet(true); },
      "say nothing but warnings, errors and what was asked for (no progress, "
      "no predicted time, no 'wrote')");
  app_.fallthrough();
  commands_ = add_commands(app_);
}

std::optional<int> Cli::parse(int argc, const char* const* argv,
                              std::ostream& out, std::ostream& err) {
  // An unknown command or option is named, with the nearest known names,
  // before the parser would report only that something was unexpected.
  if (const std::optional<std::string> unknown =
          unknown_name(app_, argc, argv)) {
    err << *unknown << "\nRun with --help for more information.\n";
    return static_cast<int>(rampart::compare::ExitCode::kInvalidInput);
  }
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are invalid input too (exit 2); --help and --version
    // exit 0.
    const int code = app_.exit(e, out, err);
    return code == 0
               ? 0
               : static_cast<int>(rampart::compare::ExitCode::kInvalidInput);
  }
  return std::nullopt;
}

const Command* Cli::chosen() const {
  for (const Command& c : commands_)
    if (*c.app) return &c;
  return nullptr;
}

int Cli::run() const {
  const Command* c = chosen();
  if (c == nullptr)
    return static_cast<int>(rampart::compare::ExitCode::kFailure);
  const std::optional<std::filesystem::path> out = c->out_dir();
  const auto body = [c, &out] {
    try {
      c->run();
      return 0;
    } catch (const std::exception& e) {
      return report_failure(e, out);
    }
  };
  if (out && (!c->supervised || c->supervised()))
    return run_supervised(*out, body);
  return body();
}

int run_cli(int argc, char** argv) {
  Cli cli;
  if (const std::optional<int> code =
          cli.parse(argc, argv, std::cout, std::cerr))
    return *code;
  return cli.run();
}

}  // namespace rampart::cli
