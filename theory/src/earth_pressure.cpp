#include "rampart/theory/earth_pressure.hpp"

#include <cmath>

#include "rampart/base/angles.hpp"

namespace rampart::theory {

bool valid_friction_angles(double phi, double delta, Invalid* why) {
  // std::to_string's six decimals are the values as the messages have
  // always shown them.
  if (!(phi > 0.0 && phi < 90.0))
    return refuse(why, "phi", std::to_string(phi), "must be in (0, 90) deg");
  if (!(delta >= 0.0 && delta <= phi))
    return refuse(
        why, "delta", std::to_string(delta),
        "must be in [0, phi] deg (phi = " + std::to_string(phi) + ")");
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

double coulomb_critical_plane_deg(double phi_deg, double delta_deg,
                                  bool passive) {
  const double phi = rad(phi_deg), td = std::tan(rad(delta_deg));
  auto K = [&](double t) {
    return passive ? std::tan(t + phi) / std::tan(t) /
                         (1.0 - td * std::tan(t + phi))
                   : std::tan(t - phi) / std::tan(t) /
                         (1.0 + td * std::tan(t - phi));
  };
  // The admissible planes: passive, tan(t + phi) tan(delta) < 1 (the wedge
  // can still be held); active, t > phi. K is unimodal on them.
  double lo = passive ? 1e-9 : phi + 1e-9;
  double hi = passive ? std::min(M_PI / 2 - phi,
                                 std::atan(1.0 / std::max(td, 1e-300)) - phi) -
                            1e-9
                      : M_PI / 2 - 1e-9;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = K(a), fb = K(b);
  for (int k = 0; k < 200 && hi - lo > 1e-13; ++k) {
    // Passive: the minimum of K; active: the maximum.
    const bool left = passive ? fa < fb : fa > fb;
    if (left) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = K(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = K(b);
    }
  }
  return deg(0.5 * (lo + hi));
}

}  // namespace rampart::theory
