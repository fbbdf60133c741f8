// What `rampart --version` prints: the release, the commit and build type
// it was built from, and the versions of the libraries it computes with
// (a result is repeated by the same commit on the same libraries).
#pragma once

#include <string>

namespace rampart::cli {

// "rampart 0.1.0 (commit 1a2b3c4d5e6f, Release build)\n"
// "Box2D 2.4.1, CGAL 5.5.1, SuiteSparse 5.12.0 (CHOLMOD 3.0.14), GLPK 5.0,
// Ipopt 3.11.9" (one line).
std::string version_text();

}  // namespace rampart::cli
