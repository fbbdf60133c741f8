// What the comparison reads back from the runs of its worker processes.
// Private to compare/.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/worker_pool.hpp"

namespace rampart::compare {

// The JSON a run that finished wrote; a run that reported success but left
// no readable file is an error of the comparison (OutputError).
inline nlohmann::json required_json(const std::filesystem::path& p) {
  std::optional<nlohmann::json> j = read_json_file(p);
  if (!j)
    throw OutputError(p.string() +
                      ": missing or unreadable after its run finished");
  return *j;
}

// Rethrows a worker's failure as the comparison's, with the worker's exit
// code (1 when it had none).
[[noreturn]] inline void throw_outcome(const std::string& what,
                                       const TaskOutcome& o) {
  throw Error(static_cast<ExitCode>(o.exit_code == 0 ? 1 : o.exit_code),
              what + ": " + o.message);
}

// Whether `dir` holds a finished run (its summary.json, written last) of
// exactly case `c` (its case.resolved.toml, rampart's version included, is
// c's): a re-run of the same comparison takes it as it is instead of
// running it again.
inline bool holds_finished_run_of(const std::filesystem::path& dir,
                                  const Case& c) {
  if (!read_json_file(dir / "summary.json")) return false;
  const std::optional<std::string> text = read_resolved_case(dir);
  return text && *text == c.to_toml();
}

}  // namespace rampart::compare
