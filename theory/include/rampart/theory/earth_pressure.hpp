// Closed-form earth pressure coefficients for a vertical wall retaining a
// horizontal cohesionless backfill (Li 2020, ch. 7). Angles in degrees; every
// coefficient is the normal component, K = 2 P_n / (gamma H^2), so that it
// compares directly with the DEM's eq 7.7 and the DLO's K.
#pragma once

#include <string>

#include "rampart/base/invalid.hpp"

namespace rampart::theory {

struct EarthPressure {
  double Kp = 0.0;
  double Ka = 0.0;
};

// Checks 0 < phi < 90 and 0 <= delta <= phi; *why names the field ("phi"
// or "delta"), its value and the rule.
bool valid_friction_angles(double phi_deg, double delta_deg,
                           Invalid* why = nullptr);

// Rankine (smooth wall; delta is not used): (1 +- sin phi) / (1 -+ sin phi).
EarthPressure rankine(double phi_deg);

// Coulomb's plane wedge, normal component of the thrust:
//   Kp = cos^2 phi / (1 - sqrt(sin(phi + delta) sin phi / cos delta))^2,
//   Ka = cos^2 phi / (1 + sqrt(sin(phi + delta) sin phi / cos delta))^2
// (the total coefficients times cos delta). An upper bound for Kp, much
// too high once delta exceeds about phi / 3.
EarthPressure coulomb(double phi_deg, double delta_deg);

// Powrie (2018) / Lancellotta (2002), a lower bound on the normal
// component (eqs 7.2-7.6), with sin(Delta) = sin(delta) / sin(phi):
//   Kp = (1 + sin phi cos(Delta + delta)) / (1 - sin phi) e^{(Delta + delta)
//   tan phi} Ka = (1 - sin phi cos(Delta - delta)) / (1 + sin phi) e^{-(Delta -
//   delta) tan phi}
EarthPressure powrie(double phi_deg, double delta_deg);

// The angle from horizontal (deg) of Coulomb's critical plane through the
// wall toe: passive, the plane minimising the wedge's resistance
// K(t) = cot t tan(t + phi) / (1 - tan delta tan(t + phi)); active, the one
// maximising the thrust K(t) = cot t tan(t - phi) / (1 + tan delta
// tan(t - phi)). delta = 0 gives Rankine's 45 -/+ phi/2; the optimum K
// equals coulomb(). The wedge reaches the surface H cot(t) from the wall.
double coulomb_critical_plane_deg(double phi_deg, double delta_deg,
                                  bool passive);

}  // namespace rampart::theory
