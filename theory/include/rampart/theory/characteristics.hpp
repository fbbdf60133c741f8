// Sokolovskii's method of characteristics for the earth pressure on a
// vertical wall retaining a horizontal, weighty, cohesionless backfill
// with wall friction delta (Sokolovskii 1960): the slip-line solution that
// Li (2020), ch. 7, uses as the reference for both K_p and K_a.
//
// Frame: wall face x = 0, backfill x > 0, surface y = 0, y downwards,
// stresses compression-positive. With p = (sigma1 + sigma3) / 2 and psi the
// angle of sigma1 from the x-axis, sigma_x = p (1 + sin phi cos 2psi),
// sigma_y = p (1 - sin phi cos 2psi), tau_xy = p sin phi sin 2psi, and
// along the two families of characteristics (mu = pi/4 - phi/2)
//   dy/dx = tan(psi + mu):  dp + 2 p tan phi dpsi = gamma (dy + tan phi dx)
//   dy/dx = tan(psi - mu):  dp - 2 p tan phi dpsi = gamma (dy - tan phi dx).
//
// Net: a Rankine zone under the surface (psi = 0 passive, pi/2 active;
// p = gamma y / (1 -+ sin phi)), a fan of `fan_lines` characteristics
// centred on the wall top (the singular point, p = 0, psi running from the
// Rankine value to the wall's), and the zone between the fan and the wall,
// where each characteristic reaching the wall takes the wall condition
// tau / sigma_x = tan delta (psi_w = (Delta + delta) / 2 passive,
// pi/2 + (Delta - delta) / 2 active, sin Delta = sin delta / sin phi) and
// reflects. Each node comes from its two predecessors by the trapezoidal
// rule on both relations, iterated to 1e-12.
//
// With no surcharge the problem has no length scale: the exact wall stress
// is sigma_x = K gamma y at every depth, so K is read at the deepest wall
// node, where the net is finest relative to the distance from the
// singular point; the discretisation error falls as the net is refined
// (characteristics_convergence measures it).
#pragma once

#include <string>

#include "rampart/base/invalid.hpp"

namespace rampart::theory {

struct CharacteristicsOptions {
  int surface_points = 200;  // characteristics from the surface (the
                             // other family), >= 2
  int fan_lines = 100;       // fan characteristics at the wall top, >= 1

  // Fields "surface_points", "fan_lines".
  bool validate(Invalid* why = nullptr) const;
};

struct CharacteristicsResult {
  bool ok = false;
  std::string message;
  double K = 0.0;          // normal component, sigma_x / (gamma y)
  double K_shallow = 0.0;  // the same at the first wall node (a check)
  int wall_nodes = 0;
  int nodes = 0;
};

// phi in (0, 90), delta in [0, phi], degrees; passive or active.
CharacteristicsResult sokolovskii(double phi_deg, double delta_deg,
                                  bool passive,
                                  const CharacteristicsOptions& options = {});

// K at the given resolution and at twice it (both counts doubled); the
// relative difference is the convergence measure.
struct CharacteristicsConvergence {
  CharacteristicsResult coarse, fine;
  double relative_change = 0.0;  // |fine - coarse| / fine
};
CharacteristicsConvergence characteristics_convergence(
    double phi_deg, double delta_deg, bool passive,
    const CharacteristicsOptions& options = {});

}  // namespace rampart::theory
