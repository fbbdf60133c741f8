// rampart dem biaxial-study RUN_DIR... --out DIR [--json]: tables and
// small-strain fits over finished biaxial runs.
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/biaxial/biaxial_study.hpp"

namespace rampart::cli {
namespace {

struct BiaxialStudyArgs {
  std::vector<std::string> runs;
  std::string out;
  bool json = false, dry_run = false, strict = false;
};

}  // namespace

Command add_biaxial_study_command(CLI::App& dem) {
  auto a = std::make_shared<BiaxialStudyArgs>();
  CLI::App* study = dem.add_subcommand(
      "biaxial-study",
      "tables and small-strain fits over finished biaxial runs: study.csv, "
      "shapes.csv, shapes.md, fits.json");
  study->add_option("runs", a->runs, "run folders (rampart dem biaxial)")
      ->required();
  add_out_option(study, &a->out)->required();
  add_json_flag(study, &a->json);
  add_strict_flag(study, &a->strict);
  add_dry_run_flag(study, &a->dry_run);
  return {study,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] {
            const std::vector<std::filesystem::path> runs(a->runs.begin(),
                                                          a->runs.end());
            plan_or_run(
                "dem biaxial-study", a->out, a->dry_run, a->json,
                [&runs] { return compare::plan_biaxial_study(runs); },
                [&] {
                  report(compare::run_biaxial_study(runs, a->out), a->out,
                         a->json, a->strict);
                });
          },
          {}};
}

}  // namespace rampart::cli
