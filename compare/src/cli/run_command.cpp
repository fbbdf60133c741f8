// rampart run [CASE.toml] [--out DIR] [--set k=v]... [--json]: the scene a
// case file describes (its scene.kind).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/case/default_case.hpp"
#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/pipeline/run_scene.hpp"
#include "rampart/compare/pipeline/scene_plan.hpp"

namespace rampart::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string case_path;  // empty: the built-in default comparison
  std::string out;        // empty: out/<case name>
  std::vector<std::string> overrides;
  bool json = false, dry_run = false, strict = false, force = false;
};

fs::path out_dir_of(const RunArgs& a) {
  if (!a.out.empty()) return a.out;
  const std::string name = a.case_path.empty()
                               ? std::string(rampart::kDefaultCaseName)
                               : fs::path(a.case_path).stem().string();
  return fs::path("out") / name;
}

void run_case(const RunArgs& a) {
  const fs::path dir = out_dir_of(a);
  const compare::Case c = load_case_or_default(a.case_path, a.overrides);
  claim_out_dir(dir, c, a.force);
  plan_or_run(
      "run", dir, a.dry_run, a.json,
      [&] { return compare::plan_scene(c, dir); },
      [&] {
        const nlohmann::json s = compare::run_scene(c, dir);
        if (s.value("scene", "") == "compare")
          if (!compare::quiet())
            std::cerr << "rampart: report: " << (dir / "report.html").string()
                      << "\n";
        report(s, dir, a.json, a.strict);
      });
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand(
      "run", "run the scene a case file describes (its scene.kind)");
  run->add_option("case", a->case_path,
                  "case file (TOML); none: the built-in default comparison "
                  "(cases/compare.toml)");
  add_out_option(run, &a->out, "output folder (default out/<case name>)");
  add_set_option(run, &a->overrides);
  add_json_flag(run, &a->json);
  add_strict_flag(run, &a->strict);
  add_dry_run_flag(run, &a->dry_run);
  add_force_flag(run, &a->force);
  return {run,
          [a] { return error_dir(out_dir_of(*a), a->dry_run); },
          [a] { run_case(*a); },
          {}};
}

}  // namespace rampart::cli
