#include "rampart/packing/library_version.hpp"

#include <CGAL/version.h>

namespace rampart::packing {

std::string cgal_version() { return CGAL_VERSION_STR; }

}  // namespace rampart::packing
