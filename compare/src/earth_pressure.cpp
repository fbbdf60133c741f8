#include "rampart/compare/earth_pressure.hpp"

#include <cmath>
#include <numbers>

namespace rampart::compare {
namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

bool valid_friction_angles(double phi, double delta, std::string* why) {
  if (!(phi > 0.0 && phi < 90.0)) {
    if (why) *why = "phi = " + std::to_string(phi) + ": must be in (0, 90) deg";
    return false;
  }
  if (!(delta >= 0.0 && delta <= phi)) {
    if (why)
      *why = "delta = " + std::to_string(delta) +
             ": must be in [0, phi] deg (phi = " + std::to_string(phi) + ")";
    return false;
  }
  return true;
}

EarthPressure rankine(double phi_deg) {
  const double s = std::sin(rad(phi_deg));
  return {(1.0 + s) / (1.0 - s), (1.0 - s) / (1.0 + s)};
}

EarthPressure coulomb(double phi_deg, double delta_deg) {
  const double phi = rad(phi_deg), delta = rad(delta_deg);
  const double root =
      std::sqrt(std::sin(phi + delta) * std::sin(phi) / std::cos(delta));
  const double c2 = std::cos(phi) * std::cos(phi);
  return {c2 / ((1.0 - root) * (1.0 - root)),
          c2 / ((1.0 + root) * (1.0 + root))};
}

EarthPressure powrie(double phi_deg, double delta_deg) {
  const double phi = rad(phi_deg), delta = rad(delta_deg);
  const double s = std::sin(phi);
  // asin of a ratio that reaches 1 at delta = phi: clamp the rounding.
  const double Delta = std::asin(std::min(1.0, std::sin(delta) / s));
  const double t = std::tan(phi);
  return {(1.0 + s * std::cos(Delta + delta)) / (1.0 - s) *
              std::exp((Delta + delta) * t),
          (1.0 - s * std::cos(Delta - delta)) / (1.0 + s) *
              std::exp(-(Delta - delta) * t)};
}

}  // namespace rampart::compare
