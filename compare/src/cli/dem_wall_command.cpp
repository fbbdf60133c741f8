// rampart dem wall --case F [--set k=v]... --out DIR [--json]: the DEM
// retaining-wall test of a case, whatever its scene.kind.
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"

namespace rampart::cli {

Command add_dem_wall_command(CLI::App& dem) {
  auto a = std::make_shared<CaseFileArgs>();
  CLI::App* wall = dem.add_subcommand(
      "wall",
      "retaining-wall DEM test: series.csv, summary.json, snapshots.json");
  add_case_file_options(wall, a.get());
  return {wall,
          [a] { return error_dir(a->out, a->dry_run); },
          [a] {
            compare::Case c =
                compare::load_case_file(a->case_path, a->overrides);
            c.set("scene.kind", std::string("wall"));
            claim_out_dir(a->out, c, a->force);
            plan_or_run(
                "dem wall", a->out, a->dry_run, a->json,
                [&c] { return compare::plan_dem_wall_job(c); },
                [&] {
                  report(compare::run_dem_wall_job(c, a->out), a->out, a->json,
                         a->strict);
                });
          },
          {}};
}

}  // namespace rampart::cli
