// Degrees and radians: the case files and the reports speak degrees, the
// formulas radians. Every conversion in the libraries goes through these two,
// so one order of operations (x * pi / 180, x * 180 / pi) holds everywhere.
#pragma once

#include <numbers>

namespace rampart {

inline double deg(double radians) { return radians * 180.0 / std::numbers::pi; }
inline double rad(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace rampart
