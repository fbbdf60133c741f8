#include "rampart/dem/library_version.hpp"

#include <box2d/b2_common.h>

namespace rampart::dem {

std::string box2d_version() {
  const std::string linked = std::to_string(b2_version.major) + "." +
                             std::to_string(b2_version.minor) + "." +
                             std::to_string(b2_version.revision);
#ifdef RAMPART_BOX2D_PACKAGE_VERSION
  const std::string package = RAMPART_BOX2D_PACKAGE_VERSION;
  if (package != linked) return package + " (b2_version " + linked + ")";
#endif
  return linked;
}

}  // namespace rampart::dem
