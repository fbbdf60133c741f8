// `rampart sweep --mpi` in a build made without MPI (no libopenmpi-dev at
// configure time): the option stays, so the command line is the same in
// every build, and says what to install instead of running.
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/study/sweep_mpi.hpp"

namespace rampart::compare {

nlohmann::json run_sweep_mpi(const Study&, const std::filesystem::path&, bool,
                             const CaseRunner&) {
  throw InputError(
      "--mpi: this rampart was built without MPI; install Debian's "
      "libopenmpi-dev and openmpi-bin (`make test` does) and build again");
}

std::string mpi_library_version() { return "none (sweep --mpi unavailable)"; }

}  // namespace rampart::compare
