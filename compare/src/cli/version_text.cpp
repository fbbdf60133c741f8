#include "cli/version_text.hpp"

#include "rampart/base/git_commit.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/study/sweep_mpi.hpp"
#include "rampart/dem/library_version.hpp"
#include "rampart/dlo/library_versions.hpp"
#include "rampart/packing/library_version.hpp"

namespace rampart::cli {

std::string version_text() {
  const std::string build =
      *rampart::kBuildType ? rampart::kBuildType : "default";
  return std::string("rampart ") + rampart::kVersion + " (commit " +
         rampart::kGitCommit + ", " + build + " build)\nBox2D " +
         dem::box2d_version() + ", CGAL " + packing::cgal_version() +
         ", SuiteSparse " + dlo::suitesparse_version() + ", GLPK " +
         dlo::glpk_version() + ", Ipopt " + dlo::ipopt_version() + ", MPI " +
         compare::mpi_library_version();
}

}  // namespace rampart::cli
