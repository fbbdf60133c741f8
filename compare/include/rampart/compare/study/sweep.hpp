// Running a study (`rampart sweep`): every expanded case into
// DIR/runs/<hash>/, resumable, in local worker processes (or by MPI ranks,
// sweep_mpi.hpp, or Slurm array tasks), then DIR/study.csv and the study
// report assembled from the per-run summaries.
//
// A run is finished when DIR/runs/<hash>/run.json records status "done"
// for that hash and its summary.json parses; "failed" records the exit
// code and the error. run.json is written by the process that started the
// run after the run ended, so a run killed half-way has none and is run
// again (its folder cleared first). A run folder belongs to the worker that
// runs it for the worker's life (DIR/runs/<hash>/.lock, core/folder_lock.hpp);
// workers die with the process that forked them (core/worker_pool.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rampart/compare/study/study.hpp"

namespace rampart::compare {

enum class RunState { kMissing, kDone, kFailed };

std::filesystem::path run_dir(const std::filesystem::path& out,
                              const StudyCase& c);
RunState run_state(const std::filesystem::path& out, const StudyCase& c);

// The cases still to run, longest expected first: those missing (and the
// failed ones with retry_failed), restricted to `subset` when given.
std::vector<std::size_t> pending_cases(
    const Study& study, const std::filesystem::path& out, bool retry_failed,
    const std::optional<std::vector<std::size_t>>& subset = std::nullopt);

// Runs one resolved case into its run folder `dir`; `study_out` is the
// study's folder, for what its runs share (a cache). The study room runs
// no scene itself: whoever starts a sweep passes the runner (the
// pipeline's run_study_scene).
using CaseRunner =
    std::function<void(const Case& c, const std::filesystem::path& dir,
                       const std::filesystem::path& study_out)>;

// Runs one case in this process: takes its folder's lock for the run's
// duration (an Error with ExitCode::kFolderOwned, touching nothing, when
// another live process holds it), clears the folder, sends the scene's
// stderr to run.log there, runs the scene with `run`. Throws its errors
// (for a worker process to turn into its exit code).
void run_study_case(const StudyCase& c, const std::filesystem::path& out,
                    const CaseRunner& run);

// Records how a run ended (run.json, written atomically), with the run's
// own wall-clock from the timing.json run_study_case left (none for a run
// that failed). `attempt` counts the runs of this case that ended (1 for
// the first; a retried failure 2, ...); a run killed before it ended does
// not count.
void record_run(const std::filesystem::path& out, const StudyCase& c,
                int exit_code, const std::string& message, int attempt);

// The attempt number the next run of a case will have.
int next_attempt(const std::filesystem::path& out, const StudyCase& c);

struct SweepOptions {
  int jobs = 0;  // worker processes; 0: the number of cores
  bool retry_failed = false;
  std::optional<Shard> shard;  // only this shard's cases; no collect
  bool quiet = false;          // no progress line
  // Asked before each run starts; false leaves it unstarted (no record,
  // so a later sweep runs it). The summary counts them as "not_started",
  // with the runs whose folder another live process owned.
  std::function<bool(const StudyCase&)> may_start;
  bool collect = true;  // assemble study.csv and the report afterwards
  CaseRunner run_case;  // runs each case; required
};

// Runs what is pending with `jobs` worker processes, a progress line on
// stderr after each run (done/total, failures, time left); then, unless
// sharded (or options.collect is false), collects the study. Returns
// {"cases", "ran", "done", "failed", "not_started"}. Without
// options.run_case: std::invalid_argument.
nlohmann::json run_sweep(const Study& study, const std::filesystem::path& out,
                         const SweepOptions& options);

// DIR/study.csv (one row per case in expansion order: hash, the axis
// values, status, exit_code, error, then every scalar summary field by
// its dotted name in sorted order; wall-clock fields go to timings.csv
// instead, so a study's table does not depend on how it was run),
// DIR/timings.csv, the report figures (study_<field>.png/pdf/svg),
// DIR/study_report.html, and DIR/summary.json, which is returned. A
// biaxial study also gets DIR/biaxial/ (run_biaxial_study over its
// finished runs: the eq 6.11 / 6.12 fits).
nlohmann::json collect_study(const Study& study,
                             const std::filesystem::path& out);

// The sbatch script of a job array: task i of n runs `rampart sweep
// STUDY --shard i/n --out DIR` (n = slurm.tasks or one per case), with
// the study's per-task resources; `--collect` assembles the study after.
// The paths are quoted for bash and for sbatch's own #SBATCH parser (any
// character but a control character: a path holding one is InputError
// under "--out", "study" or "the rampart binary").
std::string slurm_script(const Study& study,
                         const std::filesystem::path& study_file,
                         const std::filesystem::path& out,
                         const std::filesystem::path& rampart_binary);

}  // namespace rampart::compare
