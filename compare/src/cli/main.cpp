// The rampart command line (design.md §4): subcommands over the library
// modules, exit codes 0 / 1 / 2 (invalid input) / 3 (failed solve).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "rampart/base/version.hpp"
#include "rampart/compare/biaxial/biaxial_study.hpp"
#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/case/default_case.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/jobs/pack_job.hpp"
#include "rampart/compare/pipeline/compare_job.hpp"
#include "rampart/compare/pipeline/run_scene.hpp"
#include "rampart/compare/study/study.hpp"
#include "rampart/compare/study/sweep.hpp"
#include "rampart/compare/study/sweep_mpi.hpp"
#include "rampart/compare/tradeoff/tradeoff.hpp"
#include "rampart/theory/coefficient_table.hpp"

namespace rc = rampart::compare;
namespace fs = std::filesystem;

namespace {

// Runs a command body; maps exceptions to exit codes, prints the message on
// stderr and leaves error.json in the output folder when there is one.
int guarded(const std::optional<fs::path>& out_dir,
            const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const std::exception& e) {
    const rc::ExitCode code = rc::exit_code_of(e);
    std::cerr << "rampart: "
              << (code == rc::ExitCode::kInvalidInput ? "invalid input: " : "")
              << e.what() << "\n";
    if (out_dir) {
      try {
        rc::write_error_file(*out_dir, e);
      } catch (const std::exception&) {
        // The error itself was reported above; a second failure adds nothing.
      }
    }
    return static_cast<int>(code);
  }
}

void report(const nlohmann::json& summary, const fs::path& dir, bool json) {
  if (json) std::cout << summary.dump(2) << "\n";
  std::cerr << "rampart: wrote " << dir.string() << "/ (summary.json)\n";
}

struct PackArgs {
  std::vector<double> domain;
  std::string seeds = "halton";
  std::optional<double> angle;
  std::optional<std::int64_t> count;
  std::int64_t seed = 1;
  std::optional<double> chamfer, skin, min_edge;
  std::vector<double> imc_area, imc_circularity;
};

// Command-line options of `rampart pack` and the case keys they set, so a
// rule violation names the option the user typed.
const std::map<std::string, std::string>& pack_option_of_key() {
  static const std::map<std::string, std::string> m = {
      {"packing.width", "--domain"},
      {"packing.height", "--domain"},
      {"packing.seeds", "--seeds"},
      {"packing.angle", "--angle"},
      {"packing.count", "--count"},
      {"scene.seed", "--seed"},
      {"packing.chamfer", "--chamfer"},
      {"packing.min_edge", "--min-edge"},
      {"packing.skin", "--skin"},
      {"packing.imc.mean", "--imc-area/--imc-circularity"},
      {"packing.imc.sd", "--imc-area/--imc-circularity"}};
  return m;
}

rc::Case pack_case(const PackArgs& a) {
  rc::Case c;
  c.set("scene.kind", std::string("pack"));
  c.set("scene.seed", a.seed);
  c.set("packing.width", a.domain.at(0));
  c.set("packing.height", a.domain.at(1));
  c.set("packing.seeds", a.seeds);
  if (a.angle) c.set("packing.angle", *a.angle);
  if (a.count) c.set("packing.count", *a.count);
  // A command-line packing is exactly what was asked: no skin unless given.
  c.set("packing.skin", a.skin.value_or(0.0));
  if (a.chamfer) c.set("packing.chamfer", *a.chamfer);
  if (a.min_edge) c.set("packing.min_edge", *a.min_edge);
  const std::vector<double>& target =
      a.imc_area.empty() ? a.imc_circularity : a.imc_area;
  if (!target.empty()) {
    c.set("packing.imc.target",
          std::string(a.imc_area.empty() ? "circularity" : "area"));
    c.set("packing.imc.mean", target[0]);
    c.set("packing.imc.sd", target[1]);
  }
  c.validate();
  return c;
}

struct DloWallArgs {
  double phi = 30.0, delta = 0.0, cohesion = 0.0, gamma = 18000.0,
         base_phi = -1.0;
  double height = 20.0, width = 0.0, raise = 5.0, surcharge = 0.0;
  std::string condition = "A", mode = "passive", solver = "ipm";
  std::int64_t nodes = 2000;
  bool full = false;
};

const std::map<std::string, std::string>& dlo_option_of_key() {
  static const std::map<std::string, std::string> m = {
      {"dlo.phi", "--phi"},
      {"dlo.delta", "--delta"},
      {"dlo.cohesion", "--cohesion"},
      {"dlo.gamma", "--gamma"},
      {"dlo.base_phi", "--base-phi"},
      {"dlo.height", "--height"},
      {"dlo.width", "--width"},
      {"dlo.raise", "--raise"},
      {"dlo.surcharge", "--surcharge"},
      {"wall.condition", "--condition"},
      {"wall.mode", "--mode"},
      {"dlo.nodes", "--nodes"},
      {"dlo.solver", "--solver"}};
  return m;
}

rc::Case dlo_wall_case(const DloWallArgs& a) {
  rc::Case c;
  c.set("scene.kind", std::string("dlo-wall"));
  c.set("dlo.phi", a.phi);
  c.set("dlo.delta", a.delta);
  c.set("dlo.cohesion", a.cohesion);
  c.set("dlo.gamma", a.gamma);
  c.set("dlo.base_phi", a.base_phi);
  c.set("dlo.height", a.height);
  c.set("dlo.width", a.width > 0 ? a.width : 4.0 * a.height);
  c.set("dlo.raise", a.raise);
  c.set("dlo.surcharge", a.surcharge);
  c.set("wall.condition", a.condition);
  c.set("wall.mode", a.mode);
  c.set("dlo.nodes", a.nodes);
  c.set("dlo.solver", a.solver);
  c.set("dlo.adaptive", !a.full);
  c.validate();
  return c;
}

struct DloBlocksArgs {
  std::string packing, condition = "A", mode = "passive", solver = "ipm";
  double wall_friction = 0.0, mu = 0.4663, base_friction = -1.0;
  double cohesion = 0.0, density = 2660.0, raise = 0.0, surcharge = 0.0;
};

const std::map<std::string, std::string>& blocks_option_of_key() {
  static const std::map<std::string, std::string> m = {
      {"blocks.packing", "--packing"},
      {"wall.friction", "--wall-friction"},
      {"particles.friction", "--mu"},
      {"blocks.base_friction", "--base-friction"},
      {"blocks.cohesion", "--cohesion"},
      {"particles.density", "--density"},
      {"dlo.raise", "--raise"},
      {"blocks.surcharge", "--surcharge"},
      {"wall.condition", "--condition"},
      {"wall.mode", "--mode"},
      {"dlo.solver", "--solver"}};
  return m;
}

rc::Case dlo_blocks_case(const DloBlocksArgs& a) {
  rc::Case c;
  c.set("scene.kind", std::string("dlo-blocks"));
  c.set("blocks.packing", a.packing);
  c.set("wall.friction", a.wall_friction);
  c.set("particles.friction", a.mu);
  c.set("blocks.base_friction", a.base_friction);
  c.set("blocks.cohesion", a.cohesion);
  c.set("particles.density", a.density);
  c.set("dlo.raise", a.raise);
  c.set("blocks.surcharge", a.surcharge);
  c.set("wall.condition", a.condition);
  c.set("wall.mode", a.mode);
  c.set("dlo.solver", a.solver);
  c.validate();
  return c;
}

rc::InputError with_option_name(const rc::InputError& e,
                                const std::map<std::string, std::string>& m) {
  const auto it = m.find(e.key());
  if (it == m.end()) return e;
  return rc::InputError(it->second + ": " + e.what(), e.key());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rampart: granular backfill behind retaining walls, by DEM, limit "
      "analysis and theory"};
  app.set_version_flag("--version",
                       std::string("rampart ") + rampart::kVersion);
  app.require_subcommand(1);

  // rampart run CASE.toml [--out DIR] [--set k=v]... [--json]
  auto* run = app.add_subcommand(
      "run", "run the scene a case file describes (its scene.kind)");
  std::string case_path;
  std::string run_out;
  std::vector<std::string> overrides;
  bool run_json = false;
  run->add_option("case", case_path,
                  "case file (TOML); none: the built-in default comparison "
                  "(cases/compare.toml)");
  run->add_option("--out", run_out, "output folder (default out/<case name>)");
  run->add_option("--set", overrides,
                  "override a case field: key.path=value (repeatable)");
  run->add_flag("--json", run_json, "print the summary JSON on stdout");

  // rampart pack ...
  auto* pack = app.add_subcommand(
      "pack",
      "make a Voronoi packing: packing.json, packing.svg, summary.json");
  PackArgs pa;
  std::string pack_out;
  bool pack_json = false;
  pack->add_option("--domain", pa.domain, "domain width and height, m")
      ->expected(2)
      ->required();
  pack->add_option("--seeds", pa.seeds, "seed kind")
      ->check(CLI::IsMember({"uniform", "halton", "grid", "rotated-grid"}));
  pack->add_option("--angle", pa.angle, "rotated-grid angle, deg");
  pack->add_option("--count", pa.count,
                   "number of seeds (grids: the nearest lattice)")
      ->required();
  pack->add_option("--seed", pa.seed, "random seed (integer >= 0)");
  pack->add_option("--chamfer", pa.chamfer,
                   "corner cut, fraction of each edge in [0, 0.5)");
  pack->add_option("--skin", pa.skin,
                   "inward offset of every cell, m (default 0)");
  pack->add_option(
      "--min-edge", pa.min_edge,
      "collapse tessellation edges shorter than this, m (default 0)");
  auto* area = pack->add_option("--imc-area", pa.imc_area,
                                "IMC target for cell areas: MEAN,SD (m2)")
                   ->expected(2)
                   ->delimiter(',');
  auto* circ = pack->add_option("--imc-circularity", pa.imc_circularity,
                                "IMC target for circularity: MEAN,SD")
                   ->expected(2)
                   ->delimiter(',');
  area->excludes(circ);
  pack->add_option("--out", pack_out, "output folder")->required();
  pack->add_flag("--json", pack_json, "print the summary JSON on stdout");

  // rampart compare --case F [--set k=v]... --out DIR [--seeds K] [--jobs N]
  auto* compare = app.add_subcommand(
      "compare",
      "the coupled pipeline: biaxial strength, DEM wall seeds, DLO, theory, "
      "design check; summary.json, comparison.csv, figures, report.html");
  std::string compare_case, compare_out, compare_cache;
  std::vector<std::string> compare_overrides;
  std::optional<std::int64_t> compare_seeds;
  int compare_jobs = 0;
  bool compare_json = false;
  compare->add_option("--case", compare_case, "case file (TOML)")->required();
  compare->add_option("--set", compare_overrides,
                      "override a case field: key.path=value (repeatable)");
  compare->add_option("--out", compare_out, "output folder")->required();
  compare->add_option("--seeds", compare_seeds,
                      "independent DEM backfills (default compare.seeds)");
  compare->add_option("--jobs", compare_jobs,
                      "worker processes (default: the number of cores)");
  compare->add_option("--cache", compare_cache,
                      "folder of cached biaxial runs (default OUT/cache)");
  compare->add_flag("--json", compare_json, "print the summary JSON on stdout");

  // rampart sweep STUDY --out DIR [--jobs N] [--retry-failed]
  //   [--shard i/n | --collect | --emit-slurm | --mpi] [--json]
  auto* sweep = app.add_subcommand(
      "sweep",
      "a parameter study: every case of a study file into DIR/runs/<hash>/, "
      "resumable; DIR/study.csv and a study report");
  std::string sweep_study, sweep_out, sweep_shard;
  int sweep_jobs = 0;
  bool sweep_retry = false, sweep_collect = false, sweep_slurm = false,
       sweep_mpi = false, sweep_json = false;
  sweep->add_option("study", sweep_study, "study file (TOML)")->required();
  sweep->add_option("--out", sweep_out, "output folder")->required();
  sweep->add_option("--jobs", sweep_jobs,
                    "worker processes (default: the number of cores)");
  sweep->add_flag("--retry-failed", sweep_retry,
                  "run the failed cases again (finished ones are kept)");
  auto* shard_opt =
      sweep->add_option("--shard", sweep_shard,
                        "only shard i of n (i/n, 0 <= i < n); no collect");
  auto* collect_opt = sweep->add_flag(
      "--collect", sweep_collect,
      "assemble study.csv and the report from the finished runs, run nothing");
  auto* slurm_opt = sweep->add_flag(
      "--emit-slurm", sweep_slurm,
      "write DIR/sweep.sbatch, a Slurm job array over the study's shards");
  auto* mpi_opt = sweep->add_flag(
      "--mpi", sweep_mpi,
      "under mpirun: rank 0 hands out the runs, the other ranks run them");
  shard_opt->excludes(collect_opt)->excludes(slurm_opt)->excludes(mpi_opt);
  collect_opt->excludes(slurm_opt)->excludes(mpi_opt);
  slurm_opt->excludes(mpi_opt);
  sweep->add_flag("--json", sweep_json, "print the summary JSON on stdout");

  // rampart bench tradeoff [--case F] [--budget MINUTES] [--seeds N]
  //   [--jobs N] [--set k=v]... --out DIR [--json]
  auto* bench_cmd =
      app.add_subcommand("bench", "measurements of rampart itself");
  bench_cmd->require_subcommand(1);
  auto* tradeoff = bench_cmd->add_subcommand(
      "tradeoff",
      "speed against accuracy: every numerical knob of the DEM, the DLO and "
      "the characteristics around a wall case, within a time budget; "
      "tradeoff.csv, tradeoff.md and Pareto figures");
  std::string tradeoff_case, tradeoff_out;
  std::vector<std::string> tradeoff_overrides;
  rc::TradeoffOptions tradeoff_options;
  bool tradeoff_json = false;
  tradeoff->add_option("--case", tradeoff_case,
                       "wall or compare case (TOML); none: the built-in "
                       "default comparison (cases/compare.toml)");
  tradeoff->add_option("--budget", tradeoff_options.budget_minutes,
                       "minutes of wall clock for the whole measurement "
                       "(default 30)");
  tradeoff->add_option("--seeds", tradeoff_options.seeds,
                       "DEM seeds per setting (default: compare.seeds, at "
                       "least 2)");
  tradeoff->add_option("--jobs", tradeoff_options.jobs,
                       "worker processes (default: the number of cores)");
  tradeoff->add_option("--set", tradeoff_overrides,
                       "override a case field: key.path=value (repeatable)");
  tradeoff->add_option("--out", tradeoff_out, "output folder")->required();
  tradeoff->add_flag("--json", tradeoff_json,
                     "print the summary JSON on stdout");

  // rampart dem wall --case F [--set k=v]... --out DIR [--json]
  auto* dem_cmd = app.add_subcommand("dem", "discrete element scenes (Box2D)");
  dem_cmd->require_subcommand(1);
  auto* dem_wall = dem_cmd->add_subcommand(
      "wall",
      "retaining-wall DEM test: series.csv, summary.json, snapshots.json");
  std::string dem_case, dem_out;
  std::vector<std::string> dem_overrides;
  bool dem_json = false;
  dem_wall->add_option("--case", dem_case, "case file (TOML)")->required();
  dem_wall->add_option("--set", dem_overrides,
                       "override a case field: key.path=value (repeatable)");
  dem_wall->add_option("--out", dem_out, "output folder")->required();
  dem_wall->add_flag("--json", dem_json, "print the summary JSON on stdout");

  // rampart dem biaxial --case F [--set k=v]... --out DIR [--json]
  auto* dem_biaxial = dem_cmd->add_subcommand(
      "biaxial", "biaxial DEM test: series.csv, summary.json");
  dem_biaxial->add_option("--case", dem_case, "case file (TOML)")->required();
  dem_biaxial->add_option("--set", dem_overrides,
                          "override a case field: key.path=value (repeatable)");
  dem_biaxial->add_option("--out", dem_out, "output folder")->required();
  dem_biaxial->add_flag("--json", dem_json, "print the summary JSON on stdout");

  // rampart dem biaxial-study RUN_DIR... --out DIR [--json]
  auto* dem_study = dem_cmd->add_subcommand(
      "biaxial-study",
      "tables and small-strain fits over finished biaxial runs: study.csv, "
      "shapes.csv, shapes.md, fits.json");
  std::vector<std::string> study_runs;
  dem_study->add_option("runs", study_runs, "run folders (rampart dem biaxial)")
      ->required();
  dem_study->add_option("--out", dem_out, "output folder")->required();
  dem_study->add_flag("--json", dem_json, "print the summary JSON on stdout");

  // rampart theory --phi DEG --delta DEG [--json]
  auto* theory = app.add_subcommand(
      "theory",
      "earth pressure coefficients (normal components) of a vertical wall "
      "with a horizontal backfill: Rankine, Coulomb, Powrie, Sokolovskii");
  double theory_phi = 30.0, theory_delta = 0.0;
  rampart::theory::CharacteristicsOptions theory_net;
  bool theory_json = false;
  theory
      ->add_option("--phi", theory_phi, "soil friction angle, deg, in (0, 90)")
      ->required();
  theory
      ->add_option("--delta", theory_delta,
                   "wall friction angle, deg, in [0, phi]")
      ->required();
  theory->add_option("--surface-points", theory_net.surface_points,
                     "characteristics from the surface (default 200)");
  theory->add_option("--fan-lines", theory_net.fan_lines,
                     "characteristics in the wall-top fan (default 100)");
  theory->add_flag("--json", theory_json, "print JSON instead of a table");

  // rampart dlo wall|footing ...
  auto* dlo_cmd = app.add_subcommand(
      "dlo", "limit analysis by discontinuity layout optimisation");
  dlo_cmd->require_subcommand(1);
  auto* wall = dlo_cmd->add_subcommand(
      "wall", "earth pressure on a vertical wall: K, mechanism");
  DloWallArgs wa;
  std::string dlo_out;
  bool dlo_json = false;
  wall->add_option("--phi", wa.phi, "soil friction angle, deg, in (0, 90)")
      ->required();
  wall->add_option("--delta", wa.delta, "wall friction angle, deg, in [0, phi]")
      ->required();
  wall->add_option("--cohesion", wa.cohesion, "soil cohesion, Pa (default 0)");
  wall->add_option("--gamma", wa.gamma, "unit weight, N/m3 (default 18000)");
  wall->add_option("--base-phi", wa.base_phi,
                   "base interface friction, deg (default phi)");
  wall->add_option("--height", wa.height, "retained height next to the wall, m")
      ->required();
  wall->add_option("--width", wa.width,
                   "backfill width, m (default 4 x height)");
  wall->add_option("--raise", wa.raise,
                   "condition B: wall base above the base, m (default 5)");
  wall->add_option("--surcharge", wa.surcharge, "surface load, Pa (default 0)");
  wall->add_option("--condition", wa.condition,
                   "A (wall on the base) or B (raised)")
      ->required();
  wall->add_option("--mode", wa.mode, "passive or active")->required();
  wall->add_option("--nodes", wa.nodes, "target node count (default 2000)");
  wall->add_option("--solver", wa.solver, "ipm, glpk or ipopt (default ipm)");
  bool adaptive_requested = false;  // the default; the flag documents it
  auto* adaptive_flag = wall->add_flag("--adaptive", adaptive_requested,
                                       "adaptive member adding (default)");
  auto* full_flag = wall->add_flag("--full", wa.full,
                                   "every potential discontinuity at once");
  adaptive_flag->excludes(full_flag);
  wall->add_option("--out", dlo_out, "output folder")->required();
  wall->add_flag("--json", dlo_json, "print the summary JSON on stdout");

  // rampart dlo blocks --packing P ... --out DIR [--json]
  auto* blocks = dlo_cmd->add_subcommand(
      "blocks",
      "rigid-block limit analysis of a wall on an in-situ packing: K, "
      "mechanism");
  DloBlocksArgs ba;
  blocks
      ->add_option("--packing", ba.packing,
                   "packing.json of a tessellation (rampart pack, or the "
                   "packing.json of a block run)")
      ->required();
  blocks->add_option("--wall-friction", ba.wall_friction,
                     "tan(delta_w) of the wall interface (default 0)");
  blocks->add_option("--mu", ba.mu,
                     "block interface friction coefficient (default 0.4663)");
  blocks->add_option("--base-friction", ba.base_friction,
                     "base and condition B edge friction (default: --mu)");
  blocks->add_option("--cohesion", ba.cohesion,
                     "block interface cohesion, Pa (default 0)");
  blocks->add_option("--density", ba.density,
                     "block density, kg/m3 (default 2660)");
  blocks->add_option("--raise", ba.raise,
                     "condition B wall base above the base, m (default 5 "
                     "mean cell sizes)");
  blocks->add_option("--surcharge", ba.surcharge,
                     "load on the top edges, Pa (default 0)");
  blocks->add_option("--condition", ba.condition, "A or B")->required();
  blocks->add_option("--mode", ba.mode, "passive (default) or active");
  blocks->add_option("--solver", ba.solver, "ipm, glpk or ipopt (default ipm)");
  blocks->add_option("--out", dlo_out, "output folder")->required();
  blocks->add_flag("--json", dlo_json, "print the summary JSON on stdout");

  auto* footing = dlo_cmd->add_subcommand(
      "footing", "strip footing bearing capacity (validation)");
  rampart::dlo::FootingOptions fo;
  rampart::dlo::DloOptions fopt;
  fopt.nodes = 1000;
  bool smooth = false, footing_full = false;
  footing->add_option("--cohesion", fo.soil.cohesion,
                      "soil cohesion, Pa (default 1)");
  footing->add_option("--phi", fo.soil.friction_deg,
                      "soil friction angle, deg (default 0)");
  footing->add_option("--gamma", fo.soil.unit_weight,
                      "unit weight, N/m3 (default 0)");
  footing->add_option("--breadth", fo.breadth, "footing width, m (default 2)");
  footing->add_option("--depth", fo.depth, "soil depth, m (default 2)");
  footing->add_option("--extent", fo.extent,
                      "soil beyond the footing edge, m (default 3)");
  footing->add_flag("--smooth", smooth, "smooth footing (default rough)");
  footing->add_option("--nodes", fopt.nodes,
                      "target node count for the half model (default 1000)");
  footing->add_option("--solver", fopt.solver,
                      "ipm, glpk or ipopt (default ipm)");
  footing->add_flag("--full", footing_full,
                    "every potential discontinuity at once");
  footing->add_option("--out", dlo_out, "output folder")->required();
  footing->add_flag("--json", dlo_json, "print the summary JSON on stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are invalid input too (exit 2); --help and --version exit 0.
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(rc::ExitCode::kInvalidInput);
  }

  if (*run) {
    const std::string name = case_path.empty()
                                 ? std::string(rampart::kDefaultCaseName)
                                 : fs::path(case_path).stem().string();
    const fs::path dir =
        run_out.empty() ? fs::path("out") / name : fs::path(run_out);
    return guarded(dir, [&] {
      const rc::Case c =
          case_path.empty()
              ? rc::load_case_string(rampart::kDefaultCase, overrides)
              : rc::load_case_file(case_path, overrides);
      const nlohmann::json s = rc::run_scene(c, dir);
      report(s, dir, run_json);
      if (s.value("scene", "") == "compare")
        std::cerr << "rampart: report: " << (dir / "report.html").string()
                  << "\n";
    });
  }
  if (*sweep) {
    const fs::path dir = sweep_out;
    return guarded(dir, [&] {
      const rc::Study study = rc::load_study(sweep_study);
      if (sweep_slurm) {
        rc::prepare_output_dir(dir);
        fs::create_directories(dir / "slurm");
        const fs::path script = dir / "sweep.sbatch";
        rc::write_file_atomic(
            script, rc::slurm_script(study, sweep_study, dir,
                                     fs::read_symlink("/proc/self/exe")));
        fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec,
                        fs::perm_options::add);
        std::cerr << "rampart: wrote " << script.string() << " ("
                  << study.cases.size() << " cases)\n";
        return;
      }
      if (sweep_collect) {
        report(rc::collect_study(study, dir), dir, sweep_json);
        return;
      }
      if (sweep_mpi) {
        const nlohmann::json r =
            rc::run_sweep_mpi(study, dir, sweep_retry, rc::run_study_scene);
        if (!r.contains("rank")) report(r, dir, sweep_json);  // rank 0 only
        return;
      }
      rc::SweepOptions o;
      o.jobs = sweep_jobs;
      o.retry_failed = sweep_retry;
      o.run_case = rc::run_study_scene;
      if (!sweep_shard.empty()) o.shard = rc::parse_shard(sweep_shard);
      report(rc::run_sweep(study, dir, o), dir, sweep_json);
    });
  }
  if (*tradeoff) {
    const fs::path dir = tradeoff_out;
    return guarded(dir, [&] {
      const rc::Case c =
          tradeoff_case.empty()
              ? rc::load_case_string(rampart::kDefaultCase, tradeoff_overrides)
              : rc::load_case_file(tradeoff_case, tradeoff_overrides);
      report(rc::run_tradeoff(c, dir, tradeoff_options), dir, tradeoff_json);
      std::cerr << "rampart: tables: " << (dir / "tradeoff.md").string()
                << "\n";
    });
  }
  if (*compare) {
    const fs::path dir = compare_out;
    return guarded(dir, [&] {
      rc::Case c = rc::load_case_file(compare_case, compare_overrides);
      if (compare_seeds) c.set("compare.seeds", *compare_seeds);
      c.validate();
      rc::CompareRunOptions o;
      o.jobs = compare_jobs;
      o.cache = compare_cache;
      report(rc::run_compare_job(c, dir, o), dir, compare_json);
      std::cerr << "rampart: report: " << (dir / "report.html").string()
                << "\n";
    });
  }
  if (*pack) {
    const fs::path dir = pack_out;
    return guarded(dir, [&] {
      rc::Case c;
      try {
        c = pack_case(pa);
        report(rc::run_pack_job(c, dir), dir, pack_json);
      } catch (const rc::InputError& e) {
        throw with_option_name(e, pack_option_of_key());
      }
    });
  }
  if (*theory) {
    return guarded(std::nullopt, [&] {
      rampart::theory::CoefficientTableOptions to;
      to.phi = theory_phi;
      to.delta = theory_delta;
      to.net = theory_net;
      const rampart::theory::CoefficientTable t =
          rampart::theory::coefficient_table(to);
      if (t.status.kind ==
          rampart::theory::CoefficientTableStatus::Kind::kInvalidInput) {
        static const std::map<std::string, std::string> option = {
            {"phi", "--phi"},
            {"delta", "--delta"},
            {"surface_points", "--surface-points"},
            {"fan_lines", "--fan-lines"}};
        throw rc::InputError(option.at(t.status.invalid.field) + ": " +
                             t.status.invalid.message());
      }
      if (!t.status.ok()) throw rc::SolveError(t.status.message);
      const nlohmann::json out = rampart::theory::coefficient_table_json(t);
      const double kp_change = t.Kp_change_on_refinement,
                   ka_change = t.Ka_change_on_refinement;
      if (theory_json) {
        std::cout << out.dump(2) << "\n";
        return;
      }
      std::printf("phi = %g deg, delta = %g deg (normal components)\n",
                  theory_phi, theory_delta);
      std::printf("%-12s %10s %10s\n", "", "Kp", "Ka");
      for (const char* k : {"rankine", "coulomb", "powrie", "sokolovskii"})
        std::printf("%-12s %10.5f %10.5f\n", k, out[k]["Kp"].get<double>(),
                    out[k]["Ka"].get<double>());
      std::printf(
          "sokolovskii net %d x %d; doubling it changes Kp by %.1e, Ka by "
          "%.1e (relative)\n",
          theory_net.surface_points, theory_net.fan_lines, kp_change,
          ka_change);
    });
  }
  if (*dem_wall) {
    const fs::path dir = dem_out;
    return guarded(dir, [&] {
      rc::Case c = rc::load_case_file(dem_case, dem_overrides);
      c.set("scene.kind", std::string("wall"));
      report(rc::run_dem_wall_job(c, dir), dir, dem_json);
    });
  }
  if (*dem_biaxial) {
    const fs::path dir = dem_out;
    return guarded(dir, [&] {
      rc::Case c = rc::load_case_file(dem_case, dem_overrides);
      c.set("scene.kind", std::string("biaxial"));
      report(rc::run_dem_biaxial_job(c, dir), dir, dem_json);
    });
  }
  if (*dem_study) {
    const fs::path dir = dem_out;
    return guarded(dir, [&] {
      const std::vector<fs::path> runs(study_runs.begin(), study_runs.end());
      report(rc::run_biaxial_study(runs, dir), dir, dem_json);
    });
  }
  if (*wall) {
    const fs::path dir = dlo_out;
    return guarded(dir, [&] {
      try {
        report(rc::run_dlo_wall_job(dlo_wall_case(wa), dir), dir, dlo_json);
      } catch (const rc::InputError& e) {
        throw with_option_name(e, dlo_option_of_key());
      }
    });
  }
  if (*blocks) {
    const fs::path dir = dlo_out;
    return guarded(dir, [&] {
      try {
        report(rc::run_dlo_blocks_job(dlo_blocks_case(ba), dir), dir, dlo_json);
      } catch (const rc::InputError& e) {
        throw with_option_name(e, blocks_option_of_key());
      }
    });
  }
  if (*footing) {
    const fs::path dir = dlo_out;
    return guarded(dir, [&] {
      fo.rough = !smooth;
      fopt.adaptive = !footing_full;
      report(rc::run_dlo_footing_job(fo, fopt, dir), dir, dlo_json);
    });
  }
  return 1;
}
