// The inertial number of Li (2020), ch. 5, eq 5.2 (after GDR MiDi 2004):
//
//   I = gamma_dot d / sqrt(p / rho_s),
//
// the time a particle of size d takes to rearrange under pressure p over
// the time the loading takes to shear it by one radian. I well below 1e-3
// keeps a test quasi-static (1e-4 for a small-strain stiffness). The
// scenes measure it, and can set their loading speed from a target I:
//
//   wall:    gamma_dot = v / H0, p = rho_s g H0 / 2 (the mean vertical
//            stress over the retained height), so v = I H0 sqrt(g H0 / 2) / d;
//   biaxial: gamma_dot = v / H, p = the mean stress s, so v = I H sqrt(s /
//            rho_s) / d.
#pragma once

#include <cmath>

namespace rampart::dem {

inline double inertial_number(double shear_rate, double d, double p,
                              double density) {
  return p > 0 ? shear_rate * d / std::sqrt(p / density) : 0.0;
}

// The wall speed (m/s) giving inertial number I on a backfill of retained
// height H0 and particle size d under gravity g (the density cancels).
inline double wall_speed_for_inertial_number(double I, double H0, double d,
                                             double g) {
  return I * H0 * std::sqrt(g * H0 / 2.0) / d;
}

// The platen speed (m/s) giving inertial number I on a sample of height H
// and particle size d at mean stress p and particle density rho_s.
inline double platen_speed_for_inertial_number(double I, double H, double d,
                                               double p, double density) {
  return I * H * std::sqrt(p / density) / d;
}

}  // namespace rampart::dem
