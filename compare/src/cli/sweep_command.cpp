// rampart sweep STUDY --out DIR [--jobs N] [--retry-failed]
//   [--shard i/n | --collect | --emit-slurm | --mpi] [--json]:
// a parameter study, run here, by MPI ranks or as a Slurm job array, each
// case with the pipeline's runner.
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/pipeline/run_scene.hpp"
#include "rampart/compare/pipeline/scene_plan.hpp"
#include "rampart/compare/study/study.hpp"
#include "rampart/compare/study/sweep.hpp"
#include "rampart/compare/study/sweep_mpi.hpp"

namespace rampart::cli {
namespace {

namespace fs = std::filesystem;
namespace rc = rampart::compare;

struct SweepArgs {
  std::string study, out, shard;
  int jobs = 0;
  bool retry_failed = false, collect = false, emit_slurm = false, mpi = false,
       json = false, dry_run = false, strict = false;
};

// The cases this invocation runs: the shard's, or all of them.
std::vector<std::size_t> cases_to_run(const rc::Study& study,
                                      const SweepArgs& a) {
  if (!a.shard.empty())
    return rc::shard_cases(study.cases.size(), rc::parse_shard(a.shard));
  std::vector<std::size_t> all(study.cases.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  return all;
}

// The study's plan: each case planned as its run would plan it (a
// refused case is named by its hash and axis values), the costs summed.
// With --collect nothing runs, so only the study file is checked.
rc::ScenePlan plan_study(const rc::Study& study, const SweepArgs& a) {
  rc::ScenePlan plan;
  plan.scene = "sweep";
  plan.inputs = {study.file.string(), study.base.string()};
  plan.check("the study file: every field, " +
             std::to_string(study.cases.size()) + " cases against the schema");
  if (a.collect) return plan;
  const std::vector<std::size_t> cases = cases_to_run(study, a);
  const fs::path dir = a.out;
  rc::CompareRunOptions o;
  o.jobs = 1;
  o.cache = dir / "cache";
  rc::ScenePlan sum;
  for (const std::size_t k : cases) {
    const rc::StudyCase& sc = study.cases[k];
    rc::ScenePlan p;
    try {
      p = rc::plan_scene(sc.resolved, dir / "runs" / sc.hash, o);
    } catch (const rc::InputError& e) {
      std::string values;
      for (const std::string& v : sc.values)
        values += (values.empty() ? "" : ", ") + v;
      throw rc::InputError("case " + sc.hash + " (" + values + "): " + e.what(),
                           e.key());
    }
    for (const rc::PlanCost& c : p.cost) {
      auto same = std::find_if(
          sum.cost.begin(), sum.cost.end(),
          [&c](const rc::PlanCost& s) { return s.name == c.name; });
      if (same == sum.cost.end())
        sum.cost.push_back(
            {c.name, c.value, c.unit, "summed over the cases: " + c.how});
      else
        same->value += c.value;
    }
    for (const std::string& in : p.inputs) sum.inputs.push_back(in);
  }
  plan.check("every case's own checks, as its run makes them (" +
             std::to_string(cases.size()) + " to run here)");
  plan.add_cost("runs", static_cast<double>(cases.size()), "runs",
                a.shard.empty() ? "every case of the study (finished ones "
                                  "are skipped when the sweep resumes)"
                                : "the cases of shard " + a.shard);
  plan.append(sum, "");
  return plan;
}

// DIR/sweep.sbatch: the study as a Slurm job array of this binary.
void emit_slurm(const rc::Study& study, const SweepArgs& a) {
  const fs::path dir = a.out;
  // A script beside the study's results does not change them.
  rc::prepare_output_dir(dir, rc::EarlierSummary::kKeep);
  fs::create_directories(dir / "slurm");
  const fs::path script = dir / "sweep.sbatch";
  rc::write_file_atomic(script,
                        rc::slurm_script(study, a.study, dir,
                                         fs::read_symlink("/proc/self/exe")));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
  std::cerr << "rampart: wrote " << script.string() << " ("
            << study.cases.size() << " cases)\n";
}

void run_study(const rc::Study& study, const SweepArgs& a);

void run_sweep(const SweepArgs& a) {
  const fs::path dir = a.out;
  const rc::Study study = rc::load_study(a.study);
  plan_or_run(
      "sweep", dir, a.dry_run, a.json, [&] { return plan_study(study, a); },
      [&] {
        // Every case's checks before the first one runs.
        (void)plan_study(study, a);
        run_study(study, a);
      });
}

void run_study(const rc::Study& study, const SweepArgs& a) {
  const fs::path dir = a.out;
  if (a.emit_slurm) {
    emit_slurm(study, a);
    return;
  }
  if (a.collect) {
    report(rc::collect_study(study, dir), dir, a.json, a.strict);
    return;
  }
  if (a.mpi) {
    const nlohmann::json r =
        rc::run_sweep_mpi(study, dir, a.retry_failed, rc::run_study_scene);
    if (!r.contains("rank")) report(r, dir, a.json, a.strict);  // rank 0 only
    return;
  }
  rc::SweepOptions o;
  o.jobs = a.jobs;
  o.retry_failed = a.retry_failed;
  o.run_case = rc::run_study_scene;
  if (!a.shard.empty()) o.shard = rc::parse_shard(a.shard);
  report(rc::run_sweep(study, dir, o), dir, a.json, a.strict);
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "a parameter study: every case of a study file into DIR/runs/<hash>/, "
      "resumable; DIR/study.csv and a study report");
  sweep->add_option("study", a->study, "study file (TOML)")->required();
  add_out_option(sweep, &a->out)->required();
  sweep->add_option("--jobs", a->jobs,
                    "worker processes (default: the number of cores)");
  sweep->add_flag("--retry-failed", a->retry_failed,
                  "run the failed cases again (finished ones are kept)");
  CLI::Option* shard = sweep->add_option(
      "--shard", a->shard, "only shard i of n (i/n, 0 <= i < n); no collect");
  CLI::Option* collect = sweep->add_flag(
      "--collect", a->collect,
      "assemble study.csv and the report from the finished runs, run nothing");
  CLI::Option* slurm = sweep->add_flag(
      "--emit-slurm", a->emit_slurm,
      "write DIR/sweep.sbatch, a Slurm job array over the study's shards");
  CLI::Option* mpi = sweep->add_flag(
      "--mpi", a->mpi,
      "under mpirun: rank 0 hands out the runs, the other ranks run them");
  shard->excludes(collect)->excludes(slurm)->excludes(mpi);
  collect->excludes(slurm)->excludes(mpi);
  slurm->excludes(mpi);
  add_json_flag(sweep, &a->json);
  add_strict_flag(sweep, &a->strict);
  add_dry_run_flag(sweep, &a->dry_run);
  return {sweep, [a] { return error_dir(a->out, a->dry_run); },
          [a] { run_sweep(*a); }, [a] { return !a->mpi; }};
}

}  // namespace rampart::cli
