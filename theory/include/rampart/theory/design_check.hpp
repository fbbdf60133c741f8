// Eurocode 7 design check of the passive resistance in front of a wall
// (Design Approach 1): the design friction angles of each combination and
// the design K_p of every theory, to set against the DEM's mobilised K.
//
//   DA1 combination 1: A1 "+" M1 "+" R1, gamma_phi' = 1.0 and the
//     unfavourable permanent actions factored by gamma_G = 1.35;
//   DA1 combination 2: A2 "+" M2 "+" R1, gamma_phi' = 1.25 on tan phi',
//     gamma_G = 1.0.
// The passive pressure is a resistance: its characteristic value is not
// factored in C1, the disturbing side is. To compare the two combinations
// on one scale, each gives the design passive coefficient per unit of
// factored action, K_p,d / gamma_G; the smaller governs.
// Wall friction: delta_d = k phi_cv,d with phi_cv,d the factored critical
// angle, k = 2/3 for precast concrete or steel sheet piling, 1 for
// concrete cast against the soil.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rampart::theory {

struct Ec7Combination {
  std::string name;        // "DA1-C1", "DA1-C2"
  double gamma_phi = 1.0;  // on tan phi'
  double gamma_G = 1.0;    // on unfavourable permanent actions
};

// The two combinations of Design Approach 1.
std::vector<Ec7Combination> da1_combinations();

// atan(tan(phi_k) / gamma_phi), degrees.
double design_friction_deg(double phi_k_deg, double gamma_phi);

struct DesignKp {
  std::string combination;
  double phi_d = 0.0;    // deg, factored phi' (peak or critical, as given)
  double delta_d = 0.0;  // deg, k x factored phi_cv
  double rankine = 0.0, coulomb = 0.0, powrie = 0.0, sokolovskii = 0.0;
  double dlo = 0.0;  // 0 when no DLO was given
  double gamma_G = 1.0;
};

// Design K_p of each combination for strength phi_k, critical angle
// phi_cv and wall-friction factor k; `dlo` (optional) returns the DLO's
// K_p for (phi_d, delta_d) in degrees.
std::vector<DesignKp> design_passive_coefficients(
    double phi_k_deg, double phi_cv_deg, double k,
    const std::function<double(double, double)>& dlo = {});

// Index of the governing combination: the smallest K_p,d / gamma_G of the
// chosen method ("rankine", "coulomb", "powrie", "sokolovskii", "dlo").
int governing_combination(const std::vector<DesignKp>& rows,
                          const std::string& method);

}  // namespace rampart::theory
