// --solver ipopt in a build made without Ipopt (no coinor-libipopt-dev at
// configure time): the name stays a solver, so every command line reads
// the same in every build, and each solve is refused saying what to
// install.
#include <memory>

#include "lp_backends.hpp"

namespace rampart::dlo {
namespace {

class AbsentIpopt final : public LpSolver {
 public:
  const char* name() const override { return "ipopt"; }
  LpSolution solve(const LpModel&, const LpOptions&) override {
    return refused_solution(
        LpCall::kInvalidOptions,
        Invalid{"solver", "ipopt",
                "this rampart was built without Ipopt; install Debian's "
                "coinor-libipopt-dev (`make test` does) and build again"},
        "ipopt");
  }
};

}  // namespace

std::unique_ptr<LpSolver> make_ipopt_solver() {
  return std::make_unique<AbsentIpopt>();
}

}  // namespace rampart::dlo
