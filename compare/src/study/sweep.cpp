#include "rampart/compare/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "rampart/base/version.hpp"
#include "rampart/compare/biaxial/biaxial_study.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/folder_lock.hpp"
#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/compare/core/warnings.hpp"
#include "rampart/compare/core/worker_pool.hpp"
#include "study/script_words.hpp"
#include "study/study_report.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Wall-clock fields vary from run to run; they go to timings.csv.
bool is_timing(const std::string& name) {
  const std::string last = name.substr(name.rfind('.') + 1);
  return last.find("seconds") != std::string::npos || last == "ms_per_step";
}

// Scalar fields of a summary by dotted name (arrays and the embedded case
// left out); strings naming a place under the study folder made relative,
// so the table does not depend on where the study ran.
void flatten(const json& j, const std::string& prefix, const std::string& out,
             std::map<std::string, std::string>* fields) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name =
        prefix.empty() ? it.key() : prefix + "." + it.key();
    const json& v = it.value();
    if ((it.key() == "case" || it.key() == "units") && prefix.empty()) continue;
    if (v.is_object()) {
      flatten(v, name, out, fields);
    } else if (v.is_number()) {
      (*fields)[name] = format_number(v.get<double>());
    } else if (v.is_boolean()) {
      (*fields)[name] = v.get<bool>() ? "true" : "false";
    } else if (v.is_string()) {
      std::string s = v.get<std::string>();
      if (!out.empty() && s.rfind(out, 0) == 0) s = s.substr(out.size());
      (*fields)[name] = s;
    } else if (v.is_null()) {
      (*fields)[name] = "";
    }
  }
}

const char* state_name(RunState s) {
  switch (s) {
    case RunState::kDone:
      return "done";
    case RunState::kFailed:
      return "failed";
    default:
      return "missing";
  }
}

std::string duration_text(double s) {
  char buf[32];
  if (s < 90)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

// The cases a sweep covers: `subset`, or every case.
std::vector<std::size_t> case_indices(
    const Study& study, const std::optional<std::vector<std::size_t>>& subset) {
  if (subset) return *subset;
  std::vector<std::size_t> all(study.cases.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  return all;
}

// What collect_study reads from the study folder: each case's state and,
// for a finished run, its summary's scalar fields by dotted name.
struct CollectedRuns {
  std::vector<RunState> states;
  std::vector<std::map<std::string, std::string>> rows;
  std::set<std::string> names, timing_names;  // every field seen, by kind
  std::map<std::string, std::string> units;   // their units, as summaries say
  std::size_t done = 0, failed = 0, missing = 0;
  // Each finished run's folder name and its summary's warnings.
  std::vector<std::pair<std::string, json>> warnings;
};

CollectedRuns read_runs(const Study& study, const fs::path& out) {
  const std::string prefix =
      fs::absolute(out).lexically_normal().string() + "/";
  CollectedRuns runs;
  for (const StudyCase& c : study.cases) {
    const RunState s = run_state(out, c);
    runs.states.push_back(s);
    std::map<std::string, std::string> f;
    if (s == RunState::kDone) {
      const json summary = *read_json_file(run_dir(out, c) / "summary.json");
      flatten(summary, "", prefix, &f);
      const json units = summary.value("units", json::object());
      for (const auto& [path, unit] : units.items())
        if (unit.is_string()) runs.units.emplace(path, unit.get<std::string>());
      const json w = summary.value("warnings", json::array());
      f["warnings"] = warning_codes(w);
      runs.warnings.emplace_back(run_dir(out, c).filename().string(), w);
    }
    for (const auto& [k, v] : f)
      (is_timing(k) ? runs.timing_names : runs.names).insert(k);
    runs.rows.push_back(std::move(f));
    runs.done += s == RunState::kDone;
    runs.failed += s == RunState::kFailed;
    runs.missing += s == RunState::kMissing;
  }
  return runs;
}

// DIR/study.csv and DIR/timings.csv, one row per case in expansion order.
void write_study_tables(const Study& study, const CollectedRuns& runs,
                        const fs::path& out) {
  std::vector<std::string> header = {"hash"};
  for (const StudyAxis& a : study.axes) header.push_back(a.key);
  for (const char* h : {"status", "exit_code", "error"}) header.push_back(h);
  for (const std::string& n : runs.names) header.push_back(n);
  // A column's unit: the summaries' own, a case key's from the schema.
  const UnitLookup unit = [&runs](std::string_view name) {
    using Unit = std::optional<std::string>;
    if (name == "error") return Unit("");  // the failure's message
    const auto it = runs.units.find(std::string(name));
    if (it != runs.units.end()) return Unit(it->second);
    if (const FieldSpec* f = find_field(name)) return Unit(output_unit_of(*f));
    // Every number of a summary is in its units, the run record's in the
    // table; the rest is text.
    return Unit(output_unit(name).value_or(""));
  };
  std::string csv = csv_line(csv_header(header, unit));
  std::vector<std::string> th = {"hash", "status", "run_seconds"};
  for (const std::string& n : runs.timing_names) th.push_back(n);
  std::string timings = csv_line(csv_header(th, unit));
  auto field = [&](std::size_t k, const std::string& n) {
    const auto it = runs.rows[k].find(n);
    return it == runs.rows[k].end() ? std::string() : it->second;
  };
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    const StudyCase& c = study.cases[k];
    const RunState state = runs.states[k];
    const auto record = read_json_file(run_dir(out, c) / "run.json");
    std::vector<std::string> cells = {c.hash};
    for (const std::string& v : c.values) cells.push_back(v);
    cells.push_back(state_name(state));
    const bool recorded = state != RunState::kMissing && record;
    cells.push_back(recorded ? std::to_string(record->value("exit_code", 0))
                             : "");
    cells.push_back(state == RunState::kFailed ? record->value("message", "")
                                               : "");
    for (const std::string& n : runs.names) cells.push_back(field(k, n));
    csv += csv_line(cells);
    std::vector<std::string> tc = {c.hash, state_name(state),
                                   recorded && record->contains("seconds")
                                       ? format_number((*record)["seconds"])
                                       : ""};
    for (const std::string& n : runs.timing_names) tc.push_back(field(k, n));
    timings += csv_line(tc);
  }
  write_file_atomic(out / "study.csv", csv);
  write_file_atomic(out / "timings.csv", timings);
}

// A biaxial study's fits (run_biaxial_study, DIR/biaxial/) over its
// finished runs, recorded in *summary; returns their report figures.
std::vector<NamedPlot> fit_biaxial_runs(const Study& study,
                                        const CollectedRuns& runs,
                                        const fs::path& out, json* summary) {
  // A small-strain run without a positive G0 (a sample that gave way
  // within the first 0.002 %) has no stiffness to fit: left out, named.
  std::vector<fs::path> done;
  json excluded = json::array();
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    if (runs.states[k] != RunState::kDone) continue;
    const auto& row = runs.rows[k];
    const auto g0 = row.find("G0");
    const auto protocol = row.find("protocol");
    if (protocol != row.end() && protocol->second == "small-strain" &&
        g0 != row.end() && !(std::strtod(g0->second.c_str(), nullptr) > 0)) {
      excluded.push_back({{"hash", study.cases[k].hash},
                          {"reason", "G0 = " + g0->second + " <= 0"}});
      continue;
    }
    done.push_back(run_dir(out, study.cases[k]));
  }
  (*summary)["biaxial_excluded"] = excluded;
  std::vector<NamedPlot> plots;
  try {
    const json b = run_biaxial_study(done, out / "biaxial");
    (*summary)["biaxial_study"] = "biaxial/summary.json";
    if (const auto fits = read_json_file(out / "biaxial" / "fits.json"))
      plots = small_strain_fit_plots(study, runs.rows, (*fits)["all"]);
  } catch (const std::exception& e) {
    (*summary)["biaxial_study_error"] = e.what();
  }
  return plots;
}

}  // namespace

fs::path run_dir(const fs::path& out, const StudyCase& c) {
  return out / "runs" / c.hash;
}

RunState run_state(const fs::path& out, const StudyCase& c) {
  const auto record = read_json_file(run_dir(out, c) / "run.json");
  if (!record || record->value("hash", "") != c.hash) return RunState::kMissing;
  const std::string status = record->value("status", "");
  if (status == "failed") return RunState::kFailed;
  if (status == "done" && read_json_file(run_dir(out, c) / "summary.json"))
    return RunState::kDone;
  return RunState::kMissing;
}

std::vector<std::size_t> pending_cases(
    const Study& study, const fs::path& out, bool retry_failed,
    const std::optional<std::vector<std::size_t>>& subset) {
  std::vector<std::size_t> out_list;
  for (std::size_t k : case_indices(study, subset)) {
    const RunState s = run_state(out, study.cases[k]);
    if (s == RunState::kMissing || (s == RunState::kFailed && retry_failed))
      out_list.push_back(k);
  }
  std::stable_sort(
      out_list.begin(), out_list.end(), [&](std::size_t a, std::size_t b) {
        return study.cases[a].expected_cost > study.cases[b].expected_cost;
      });
  return out_list;
}

// A run folder is its worker's for the worker's life (DIR/.lock): a sweep
// resumed while an earlier worker still runs, or a second sweep of the same
// study, leaves that run alone instead of clearing it under the writer.
FolderLock own_run_folder(const fs::path& dir) {
  std::string owner;
  std::optional<FolderLock> lock = FolderLock::try_take(dir, &owner);
  if (!lock)
    throw Error(ExitCode::kFolderOwned,
                dir.string() + " is owned by live process " +
                    (owner.empty() ? std::string("?") : owner) +
                    " (its .lock is held)");
  // What an earlier, unfinished attempt left goes; the lock file stays.
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec))
    if (it->path().filename() != FolderLock::kFileName) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  return std::move(*lock);
}

void run_study_case(const StudyCase& c, const fs::path& out,
                    const CaseRunner& run) {
  const fs::path dir = run_dir(out, c);
  const FolderLock lock = own_run_folder(dir);
  // The scene's progress lines would interleave with the other workers'.
  if (std::freopen((dir / "run.log").c_str(), "w", stderr) == nullptr)
    throw OutputError((dir / "run.log").string() + ": cannot write");
  const auto start = std::chrono::steady_clock::now();
  run(c.resolved, dir, out);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  write_json_atomic(dir / "timing.json", {{"seconds", seconds}});
}

int next_attempt(const fs::path& out, const StudyCase& c) {
  const auto record = read_json_file(run_dir(out, c) / "run.json");
  if (!record || record->value("hash", "") != c.hash) return 1;
  return record->value("attempt", 1) + 1;
}

void record_run(const fs::path& out, const StudyCase& c, int exit_code,
                const std::string& message, int attempt) {
  const fs::path dir = run_dir(out, c);
  fs::create_directories(dir);
  const auto timing = read_json_file(dir / "timing.json");
  const double seconds = timing ? timing->value("seconds", NAN) : NAN;
  json r = {
      {"hash", c.hash},         {"status", exit_code == 0 ? "done" : "failed"},
      {"exit_code", exit_code}, {"message", message},
      {"attempt", attempt},     {"rampart_version", kVersion}};
  if (std::isfinite(seconds)) r["seconds"] = seconds;
  write_json_atomic(dir / "run.json", r);
}

json run_sweep(const Study& study, const fs::path& out,
               const SweepOptions& options) {
  if (!options.run_case)
    throw std::invalid_argument("run_sweep: no case runner");
  prepare_output_dir(out);
  std::optional<std::vector<std::size_t>> subset;
  if (options.shard) subset = shard_cases(study.cases.size(), *options.shard);
  const std::vector<std::size_t> todo =
      pending_cases(study, out, options.retry_failed, subset);
  const std::size_t total = subset ? subset->size() : study.cases.size();
  // "done" counts every case that has ended, failures included; the
  // failures kept from an earlier sweep are among them.
  std::size_t done = total - todo.size(), failed = 0, ran = 0;
  if (!options.retry_failed)
    for (std::size_t k : case_indices(study, subset))
      failed += run_state(out, study.cases[k]) == RunState::kFailed;
  double cost_todo = 0, cost_done = 0;
  for (std::size_t k : todo) cost_todo += study.cases[k].expected_cost;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::function<void()>> tasks;
  std::vector<int> attempts;
  for (std::size_t k : todo) {
    attempts.push_back(next_attempt(out, study.cases[k]));
    tasks.push_back(
        [&, k] { run_study_case(study.cases[k], out, options.run_case); });
  }
  auto progress = [&] {
    if (options.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    std::string left = "";
    if (cost_done > 0 && cost_todo > cost_done)
      left = ", ~" +
             duration_text(elapsed * (cost_todo - cost_done) / cost_done) +
             " left";
    if (!quiet())
      std::fprintf(stderr, "rampart: sweep %zu/%zu done, %zu failed%s\n", done,
                   total, failed, left.c_str());
  };
  progress();
  std::size_t not_started = 0;
  TaskGate gate = nullptr;
  if (options.may_start)
    gate = [&](std::size_t t) {
      const StudyCase& c = study.cases[todo[t]];
      if (options.may_start(c)) return true;
      ++not_started;
      cost_todo -= c.expected_cost;
      return false;
    };
  (void)run_in_processes(
      tasks, options.jobs,
      [&](std::size_t t, const TaskOutcome& o) {
        const StudyCase& c = study.cases[todo[t]];
        if (o.exit_code == static_cast<int>(ExitCode::kFolderOwned)) {
          // Not this sweep's to run or to record: a later sweep runs it.
          std::fprintf(stderr, "rampart: sweep: run %s left alone: %s\n",
                       c.hash.c_str(), o.message.c_str());
          ++not_started;
          cost_todo -= c.expected_cost;
          return;
        }
        record_run(out, c, o.exit_code, o.message, attempts[t]);
        ++done;
        ++ran;
        if (o.exit_code != 0) ++failed;
        cost_done += c.expected_cost;
        progress();
      },
      gate);
  json summary = {{"cases", total},
                  {"ran", ran},
                  {"done", done - failed},
                  {"failed", failed},
                  {"not_started", not_started}};
  if (!options.shard && options.collect) (void)collect_study(study, out);
  return summary;
}

json collect_study(const Study& study, const fs::path& out) {
  prepare_output_dir(out);
  const CollectedRuns runs = read_runs(study, out);
  write_study_tables(study, runs, out);
  json summary = {{"study", study.file.string()},
                  {"cases", study.cases.size()},
                  {"done", runs.done},
                  {"failed", runs.failed},
                  {"missing", runs.missing},
                  {"rampart_version", kVersion}};
  add_run_warning_counts(summary, runs.warnings);
  std::vector<NamedPlot> extra;
  // A biaxial study: the small-strain fits over its finished runs.
  if (!study.cases.empty() &&
      study.cases[0].resolved.get_string("scene.kind") == "biaxial" &&
      runs.done > 0)
    extra = fit_biaxial_runs(study, runs, out, &summary);
  summary["figures"] = write_study_report(
      study, runs.rows,
      std::to_string(study.cases.size()) + " cases: " +
          std::to_string(runs.done) + " done, " + std::to_string(runs.failed) +
          " failed, " + std::to_string(runs.missing) + " not run.",
      extra, out);
  write_json_atomic(out / "summary.json", with_units(summary, case_path_unit));
  return summary;
}

std::string slurm_script(const Study& study, const fs::path& study_file,
                         const fs::path& out, const fs::path& rampart_binary) {
  const std::size_t cases = study.cases.size();
  const std::size_t n =
      study.slurm.tasks > 0
          ? std::min<std::size_t>(cases,
                                  static_cast<std::size_t>(study.slurm.tasks))
          : cases;
  // Every path goes through script_path (no control characters) and is
  // quoted for the reader of its line (script_words.hpp).
  const std::string abs_out =
      script_path(fs::absolute(out).lexically_normal(), "--out");
  const std::string abs_study =
      script_path(fs::absolute(study_file).lexically_normal(), "study");
  const std::string binary = script_path(
      fs::absolute(rampart_binary).lexically_normal(), "the rampart binary");
  std::string s = "#!/bin/bash\n";
  s += "# rampart sweep as a Slurm job array: task i of " + std::to_string(n) +
       " runs shard i/" + std::to_string(n) + " of the study's " +
       std::to_string(cases) +
       " cases. Assemble the study afterwards with\n#   " + sh_quoted(binary) +
       " sweep " + sh_quoted(abs_study) + " --collect --out " +
       sh_quoted(abs_out) + "\n";
  s += "#SBATCH --job-name=rampart-" + sbatch_name(study_file.stem().string()) +
       "\n";
  s += "#SBATCH --array=0-" + std::to_string(n == 0 ? 0 : n - 1) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(study.slurm.cpus_per_task) +
       "\n";
  s += "#SBATCH --mem=" + study.slurm.mem + "\n";
  s += "#SBATCH --time=" + study.slurm.time + "\n";
  if (!study.slurm.partition.empty())
    s += "#SBATCH --partition=" + study.slurm.partition + "\n";
  s += "#SBATCH --output=" +
       sbatch_file_quoted((fs::path(abs_out) / "slurm").string() + "/",
                          "%A_%a.out") +
       "\n";
  s += "exec " + sh_quoted(binary) + " sweep " + sh_quoted(abs_study) +
       " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(n) + "\" --jobs " +
       std::to_string(study.slurm.cpus_per_task) + " --out " +
       sh_quoted(abs_out) + "\n";
  return s;
}

}  // namespace rampart::compare
