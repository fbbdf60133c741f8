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
  bool json = false;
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
  return {study, [a] { return std::filesystem::path(a->out); },
          [a] {
            const std::vector<std::filesystem::path> runs(a->runs.begin(),
                                                          a->runs.end());
            report(compare::run_biaxial_study(runs, a->out), a->out, a->json);
          }};
}

}  // namespace rampart::cli
