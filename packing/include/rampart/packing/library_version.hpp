// The version of the geometry library the packings are built with, for
// `rampart --version`.
#pragma once

#include <string>

namespace rampart::packing {

// "5.5.1": CGAL's CGAL_VERSION_STR (header-only: the version compiled in).
std::string cgal_version();

}  // namespace rampart::packing
