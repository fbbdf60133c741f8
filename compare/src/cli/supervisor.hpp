// A run that is interrupted says so. The command runs in a child process
// while this one waits: on SIGINT, SIGTERM or SIGHUP the waiting parent
// passes the signal on, waits for the child to end and leaves error.json
// in the output folder with "status": "interrupted", the signal and the
// sub-runs that had finished (each folder under it holding its
// summary.json: the comparison's seeds and limit analyses, a study's
// runs), then exits 128 + the signal (130 for SIGINT, 143 for SIGTERM).
// A child killed by any other signal (SIGKILL, out of memory) is recorded
// the same way with "status": "killed". The child dies with the parent
// (PR_SET_PDEATHSIG), so a SIGKILL to the parent still ends the run.
// Waiting in a parent keeps the computing process free of signal
// handlers: Box2D steps and LP solves cannot be stopped part-way, and the
// parent's record needs nothing from them.
#pragma once

#include <filesystem>
#include <functional>

namespace rampart::cli {

// Runs `body` (returning the exit code) in a child process and returns its
// exit code, or 128 + the signal that ended it, with the record above in
// `out`.
int run_supervised(const std::filesystem::path& out,
                   const std::function<int()>& body);

}  // namespace rampart::cli
