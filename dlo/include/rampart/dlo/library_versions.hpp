// The versions of the solver libraries the limit analysis links, for
// `rampart --version`.
#pragma once

#include <string>

namespace rampart::dlo {

// "5.12.0 (CHOLMOD 3.0.14)": the SuiteSparse headers compiled against.
std::string suitesparse_version();
// "5.0": glp_version() of the GLPK linked.
std::string glpk_version();
// "3.11.9": IPOPT_VERSION of the Ipopt headers compiled against.
std::string ipopt_version();

}  // namespace rampart::dlo
