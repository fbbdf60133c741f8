#include "rampart/dlo/library_versions.hpp"

#if RAMPART_WITH_IPOPT
#include <IpoptConfig.h>
#endif
#include <SuiteSparse_config.h>
#include <cholmod.h>
#include <glpk.h>

namespace rampart::dlo {

std::string suitesparse_version() {
  return std::to_string(SUITESPARSE_MAIN_VERSION) + "." +
         std::to_string(SUITESPARSE_SUB_VERSION) + "." +
         std::to_string(SUITESPARSE_SUBSUB_VERSION) + " (CHOLMOD " +
         std::to_string(CHOLMOD_MAIN_VERSION) + "." +
         std::to_string(CHOLMOD_SUB_VERSION) + "." +
         std::to_string(CHOLMOD_SUBSUB_VERSION) + ")";
}

std::string glpk_version() { return glp_version(); }

std::string ipopt_version() {
#if RAMPART_WITH_IPOPT
  return IPOPT_VERSION;
#else
  return "none (--solver ipopt unavailable)";
#endif
}

}  // namespace rampart::dlo
