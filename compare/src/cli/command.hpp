// What every subcommand of the command line is made of, and the helpers
// they share: the options every command spells the same way (--out,
// --set, --json, the case file), the summary report, and the error.json a
// failed command leaves behind.
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/out_dir_check.hpp"
#include "rampart/compare/core/scene_plan.hpp"

namespace rampart::cli {

// One leaf subcommand, as main() runs it once the arguments are parsed.
struct Command {
  CLI::App* app = nullptr;  // chosen when *app after parsing
  // Where a failure leaves error.json; nullopt: nowhere (no output folder).
  std::function<std::optional<std::filesystem::path>()> out_dir;
  // The command's body; it throws, and main() maps the exception to the
  // exit code (rampart/compare/core/output.hpp).
  std::function<void()> run;
  // Whether the run waits in a supervising parent that records an
  // interruption (cli/supervisor.hpp); empty: whenever there is an output
  // folder. MPI ranks run unsupervised (mpirun owns their processes).
  std::function<bool()> supervised;
};

// A subcommand grouping others ("dem", "dlo", "bench"): one of them must
// be given.
CLI::App* add_group(CLI::App& parent, const std::string& name,
                    const std::string& help);

// --out DIR.
CLI::Option* add_out_option(CLI::App* app, std::string* out,
                            const std::string& help = "output folder");
// --set key.path=value (repeatable).
CLI::Option* add_set_option(CLI::App* app, std::vector<std::string>* set);
// --json: the summary on stdout.
CLI::Option* add_json_flag(CLI::App* app, bool* json);

// --strict: any validity warning of the run's summary is exit code 4 (the
// outputs written all the same), for scripted pipelines.
CLI::Option* add_strict_flag(CLI::App* app, bool* strict);

// --force: write into a folder that holds another case's run (below).
CLI::Option* add_force_flag(CLI::App* app, bool* force);

// A folder holding another case's outputs (its case.resolved.toml is not
// the resolved `c`, or it holds a study's summary.json and no case) is
// refused, exit 2 under the key "out", unless `force`: one folder, one
// case, so that no run's outputs are overwritten or mixed with another's by
// a mistyped --out. The same case runs again as before (and a comparison
// takes its finished sub-runs as they are).
void claim_out_dir(const std::filesystem::path& out, const compare::Case& c,
                   bool force);

// --dry-run: every check the run would make, the plan, and nothing
// computed or written (docs/user-guide.md, "Checking a run first").
CLI::Option* add_dry_run_flag(CLI::App* app, bool* dry_run);

// The options of a scene run from a case file: --case F (required),
// --set k=v..., --out DIR (required), --json, --strict, --dry-run,
// --force, in that order.
struct CaseFileArgs {
  std::string case_path, out;
  std::vector<std::string> overrides;
  bool json = false, dry_run = false, strict = false, force = false;
};
void add_case_file_options(CLI::App* app, CaseFileArgs* args);

// The case file with the --set overrides; an empty path is the built-in
// default comparison (cases/compare.toml).
compare::Case load_case_or_default(const std::string& path,
                                   const std::vector<std::string>& overrides);

// Where a failure leaves error.json: `out`, or nowhere on a dry run (it
// writes nothing, not even its error).
std::optional<std::filesystem::path> error_dir(const std::filesystem::path& out,
                                               bool dry_run);

// What a computing command does once its arguments are read: `out` is
// checked (an unusable folder stops it before anything is computed);
// then with --dry-run the plan is printed (stderr; with --json also on
// stdout) and nothing runs, otherwise `run` runs (each job makes its
// plan's checks itself before it computes).
void plan_or_run(const std::string& command, const std::filesystem::path& out,
                 bool dry_run, bool json,
                 const std::function<compare::ScenePlan()>& plan,
                 const std::function<void()>& run);

// The plan of a dry run: human lines on stderr; with --json the same as
// JSON on stdout ({"dry_run": true, "command", "out", and the plan's
// fields}).
void report_plan(const std::string& command, const compare::ScenePlan& plan,
                 const compare::OutDirCheck& out, bool json);

// The summary on stdout when --json was given; its validity warnings
// ("rampart: warning [code]: message") and the folder on stderr. With
// `strict` a summary with a warning throws WarningsError (exit 4) once
// everything is written and said.
void report(const nlohmann::json& summary, const std::filesystem::path& dir,
            bool json, bool strict);

// Prints the failure on stderr ("rampart: invalid input: ..." for an
// InputError), leaves error.json in `out_dir` when there is one, and
// returns the exit code.
int report_failure(const std::exception& e,
                   const std::optional<std::filesystem::path>& out_dir);

}  // namespace rampart::cli
