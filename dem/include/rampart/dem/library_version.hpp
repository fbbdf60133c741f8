// The version of the physics engine the DEM links, for `rampart --version`.
#pragma once

#include <string>

namespace rampart::dem {

// "2.4.1": the installed Box2D package's version, and beside it the linked
// library's own b2_version where that says otherwise ("2.4.1 (b2_version
// 2.4.0)": the 2.4.1 release did not update it).
std::string box2d_version();

}  // namespace rampart::dem
