#include "lp_backends.hpp"

namespace rampart::dlo {

std::unique_ptr<LpSolver> make_lp_solver(const std::string& name) {
  if (name == "ipm") return make_interior_point_solver();
  if (name == "glpk") return make_glpk_solver();
  if (name == "ipopt") return make_ipopt_solver();
  return nullptr;
}

}  // namespace rampart::dlo
