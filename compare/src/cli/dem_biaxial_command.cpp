// rampart dem biaxial --case F [--set k=v]... --out DIR [--json]: the
// biaxial DEM test of a case, whatever its scene.kind.
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/jobs/dem_biaxial_job.hpp"

namespace rampart::cli {

Command add_dem_biaxial_command(CLI::App& dem) {
  auto a = std::make_shared<CaseFileArgs>();
  CLI::App* biaxial = dem.add_subcommand(
      "biaxial", "biaxial DEM test: series.csv, summary.json");
  add_case_file_options(biaxial, a.get());
  return {biaxial,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] {
            compare::Case c =
                compare::load_case_file(a->case_path, a->overrides);
            c.set("scene.kind", std::string("biaxial"));
            claim_out_dir(a->out, c, a->force);
            plan_or_run(
                "dem biaxial", a->out, a->dry_run, a->json,
                [&c] { return compare::plan_dem_biaxial_job(c); },
                [&] {
                  report(compare::run_dem_biaxial_job(c, a->out), a->out,
                         a->json, a->strict);
                });
          },
          {}};
}

}  // namespace rampart::cli
