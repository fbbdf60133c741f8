// rampart compare --case F [--set k=v]... --out DIR [--seeds K] [--jobs N]
// [--cache DIR] [--json]: the coupled pipeline of one wall case.
#include <iostream>
#include <memory>

#include "cli/case_options.hpp"
#include "cli/commands.hpp"
#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/pipeline/compare_job.hpp"
#include "rampart/compare/pipeline/scene_plan.hpp"

namespace rampart::cli {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string case_path, out, cache;
  std::vector<std::string> overrides;
  CaseOptionValues options;  // --seeds
  int jobs = 0;
  bool json = false, dry_run = false, strict = false, force = false;
};

void run_compare(const CompareArgs& a) {
  const fs::path dir = a.out;
  // A command over a case file speaks its keys: its messages name them,
  // as the file's and --set's do.
  compare::Case c = compare::load_case_file(a.case_path, a.overrides);
  apply_case_options("compare", a.options, &c);
  c.validate();
  compare::CompareRunOptions o;
  o.jobs = a.jobs;
  o.cache = a.cache;
  // The cache is written too: a given one must be usable as well.
  if (!a.cache.empty()) (void)compare::check_out_dir(a.cache, "--cache");
  compare::Case as_run = c;  // the comparison runs as scene.kind "compare"
  as_run.set("scene.kind", std::string("compare"));
  claim_out_dir(dir, as_run, a.force);
  plan_or_run(
      "compare", dir, a.dry_run, a.json,
      [&] { return compare::plan_compare_job(c, dir, o); },
      [&] {
        const nlohmann::json summary = compare::run_compare_job(c, dir, o);
        if (!compare::quiet())
          std::cerr << "rampart: report: " << (dir / "report.html").string()
                    << "\n";
        report(summary, dir, a.json, a.strict);
      });
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "the coupled pipeline: biaxial strength, DEM wall seeds, DLO, theory, "
      "design check; summary.json, comparison.csv, figures, report.html");
  cmd->add_option("--case", a->case_path, "case file (TOML)")->required();
  add_set_option(cmd, &a->overrides);
  add_out_option(cmd, &a->out)->required();
  add_case_options(cmd, "compare", &a->options);
  cmd->add_option("--jobs", a->jobs,
                  "worker processes (default: the number of cores)");
  cmd->add_option("--cache", a->cache,
                  "folder of cached biaxial runs (default OUT/cache)");
  add_json_flag(cmd, &a->json);
  add_strict_flag(cmd, &a->strict);
  add_dry_run_flag(cmd, &a->dry_run);
  add_force_flag(cmd, &a->force);
  return {cmd,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_compare(*a); },
          {}};
}

}  // namespace rampart::cli
