// A study under MPI (`mpirun -n K rampart sweep STUDY --mpi --out DIR`,
// Debian's OpenMPI): rank 0 hands out the pending runs one at a time,
// longest first, to whichever rank asks, and runs cases itself between
// messages; every rank runs each case in a forked child process (the run
// never touches MPI). A run whose child dies by a signal is handed out
// again (once); a run that fails is recorded like a local one. Rank 0
// alone writes run.json records and, at the end, the study table.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rampart/compare/study/study.hpp"
#include "rampart/compare/study/sweep.hpp"

namespace rampart::compare {

// Initialises and finalises MPI itself. Returns on every rank; rank 0's
// result is the sweep summary ({"cases", "ran", "done", "failed",
// "ranks"}), the other ranks' {"rank": r, "ran": n}. Every rank runs its
// cases with `run` (sweep.hpp); without one: std::invalid_argument.
nlohmann::json run_sweep_mpi(const Study& study,
                             const std::filesystem::path& out,
                             bool retry_failed, const CaseRunner& run);

// The MPI library this rampart was built with ("Open MPI v4.1.4"), or
// "none (sweep --mpi unavailable)" in a build made without MPI.
std::string mpi_library_version();

}  // namespace rampart::compare
