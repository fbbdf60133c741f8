// Output infrastructure shared by every rampart command: the exit-code
// convention, the error types that carry it, and atomic file writing so a
// killed run never leaves a truncated result behind (docs/user-guide.md).
#pragma once

#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rampart/base/invalid.hpp"

namespace rampart::compare {

// Process exit codes; scripts depend on these numbers, so never renumber.
enum class ExitCode {
  kOk = 0,
  kFailure = 1,       // anything else (I/O, internal errors)
  kInvalidInput = 2,  // the message names the field and the rule
  kSolveFailed = 3,   // infeasible, unbounded, blow-up: the message says which
  kWarnings = 4,      // --strict: the run finished with validity warnings
  // A sweep's worker found its run folder owned by another live process
  // (core/folder_lock.hpp) and left it alone; never rampart's own exit code.
  kFolderOwned = 75,
};

// Short machine-readable name for error.json: "ok", "failure",
// "invalid_input", "solve_failed", "warnings", "folder_owned".
std::string_view exit_code_name(ExitCode code);

// Base of every error the CLI maps to an exit code.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message);
  ExitCode exit_code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad case data or command-line input (exit 2). `key` is the dotted case
// key at fault when there is one, so tools can point at it.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message, std::string key = {});
  // A refused value: the message is `where` + why.message(). A module's
  // failure is renamed to the case key first (renamed(why, key)), so the
  // message and the key name what the user wrote.
  InputError(const Invalid& why, std::string key, std::string_view where = {});
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// A solve that ran but did not produce an answer (exit 3).
class SolveError : public Error {
 public:
  explicit SolveError(const std::string& message);
};

// --strict and the finished run's summary has validity warnings (exit 4).
class WarningsError : public Error {
 public:
  explicit WarningsError(const std::string& message);
};

// Writing results failed (exit 1); the message names the file and the step.
class OutputError : public Error {
 public:
  explicit OutputError(const std::string& message);
};

// Exit code for any exception: an Error's own code, otherwise kFailure.
ExitCode exit_code_of(const std::exception& e);

// 16 hex digits of the 64-bit FNV-1a hash of `text` (content hashes of
// cases: stable across runs and machines).
std::string fnv1a_hex(std::string_view text);

// Shortest text that parses back to exactly `value` ("0.1", "1", "1e-07",
// "nan", "inf", "-inf").
std::string format_number(double value);

// Writes `content` to a temporary file `.NAME.tmp-PID-N` in the same
// directory, flushes it to disk, then renames it over `path`, so readers see
// the old file or the new one, never a partial one. Throws OutputError
// naming the failed step; no temporary file is left behind on failure (one
// left by a killed process is removed by the next prepare_output_dir).
// Test hook: with RAMPART_TEST_PAUSE_BEFORE_RENAME=NAME in the environment,
// the writer of a file named NAME stops for good with its temporary file
// written, so a test can kill a run during its final writes.
void write_file_atomic(const std::filesystem::path& path,
                       std::string_view content);

// Pretty JSON (2-space indent, trailing newline), written atomically.
void write_json_atomic(const std::filesystem::path& path,
                       const nlohmann::json& value);

// The JSON in a file; nullopt when it is missing or does not parse (e.g.
// a run's summary that was never written).
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& path);

// What prepare_output_dir does with an earlier run's summary.json.
enum class EarlierSummary {
  kRemove,  // a run that writes DIR/summary.json last (every job)
  kKeep,    // writes beside a run's results without changing them
};

// The start of a run into `dir` (docs/user-guide.md, "The output folder"):
// creates it (and parents) if needed, then, before anything else is
// written, removes the earlier run's completion marker summary.json (unless
// kKeep), its error.json and the temporary files `.NAME.tmp-PID-N` of
// writers that are no longer alive. So a folder never shows an old success
// beside a new failure or new partial files. Throws OutputError if `dir`
// exists as a non-directory or cannot be created or cleared.
void prepare_output_dir(const std::filesystem::path& dir,
                        EarlierSummary earlier = EarlierSummary::kRemove);

// Removes the temporary files of write_file_atomic left in `dir` (not its
// sub-folders) by writers that died; those of live processes stay.
// Returns how many it removed.
int remove_stale_temporaries(const std::filesystem::path& dir);

// Writes DIR/error.json = {"exit_code", "kind", "message", "key"?,
// "rampart_version"}, creating DIR if needed; an earlier summary.json is
// removed first, so the folder never reads as finished beside its failure.
// Returns the file's path.
std::filesystem::path write_error_file(const std::filesystem::path& dir,
                                       ExitCode exit_code,
                                       std::string_view message,
                                       std::string_view key = {});

// Same, deriving code, message and key from the exception.
std::filesystem::path write_error_file(const std::filesystem::path& dir,
                                       const std::exception& error);

}  // namespace rampart::compare
