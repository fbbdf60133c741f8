// rampart bench tradeoff [--case F] [--budget MINUTES] [--seeds N]
//   [--jobs N] [--set k=v]... --out DIR [--json]: speed against accuracy
// of every numerical knob around a wall case.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/tradeoff/tradeoff.hpp"

namespace rampart::cli {
namespace {

namespace fs = std::filesystem;

struct TradeoffArgs {
  std::string case_path, out;  // case empty: the built-in default
  std::vector<std::string> overrides;
  compare::TradeoffOptions options;
  bool json = false, dry_run = false, strict = false;
};

void run_tradeoff(const TradeoffArgs& a) {
  const fs::path dir = a.out;
  const compare::Case c = load_case_or_default(a.case_path, a.overrides);
  plan_or_run(
      "bench tradeoff", dir, a.dry_run, a.json,
      [&] { return compare::plan_tradeoff(c, a.options); },
      [&] {
        report(compare::run_tradeoff(c, dir, a.options), dir, a.json, a.strict);
        if (!compare::quiet())
          std::cerr << "rampart: tables: " << (dir / "tradeoff.md").string()
                    << "\n";
      });
}

}  // namespace

Command add_tradeoff_command(CLI::App& bench) {
  auto a = std::make_shared<TradeoffArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "tradeoff",
      "speed against accuracy: every numerical knob of the DEM, the DLO and "
      "the characteristics around a wall case, within a time budget; "
      "tradeoff.csv, tradeoff.md and Pareto figures");
  cmd->add_option("--case", a->case_path,
                  "wall or compare case (TOML); none: the built-in "
                  "default comparison (cases/compare.toml)");
  cmd->add_option("--budget", a->options.budget_minutes,
                  "minutes of wall clock for the whole measurement "
                  "(default 30)");
  cmd->add_option("--seeds", a->options.seeds,
                  "DEM seeds per setting (default: compare.seeds, at "
                  "least 2)");
  cmd->add_option("--jobs", a->options.jobs,
                  "worker processes (default: the number of cores)");
  add_set_option(cmd, &a->overrides);
  add_out_option(cmd, &a->out)->required();
  add_json_flag(cmd, &a->json);
  add_strict_flag(cmd, &a->strict);
  add_dry_run_flag(cmd, &a->dry_run);
  return {cmd,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_tradeoff(*a); },
          {}};
}

}  // namespace rampart::cli
