// Eurocode 7 design check of the passive resistance in front of a wall
// (EN 1997-1, 2.4.7.3 and Annex A, recommended values): the design
// strength of each combination, the design K_p of every theory, the
// design passive force with its lever arm and, given a design action on
// the wall, the utilisation.
//
//   combination  actions        materials          resistance
//   DA1-C1       A1: 1.35, 1.5  M1: gamma_phi' 1.0  R1: gamma_R;e 1.0
//   DA1-C2       A2: 1.0,  1.3  M2: gamma_phi' 1.25 R1: gamma_R;e 1.0
//   DA2          A1: 1.35, 1.5  M1: gamma_phi' 1.0  R2: gamma_R;e 1.4
//   DA3          A1: 1.35, 1.5  M2: gamma_phi' 1.25 R3: gamma_R;e 1.0
// (actions: gamma_G on unfavourable permanent, gamma_Q on variable; the
// action that pushes a wall into its passive soil comes from the structure,
// so DA3 factors it by A1). gamma_phi' divides tan phi'. The passive soil is
// the resistance: its force P_p,d = K_p,d (gamma H^2 / 2 + q H) from the
// design strengths, divided by gamma_R;e, with the surcharge q on the
// passive side (favourable, permanent: factor 1.0) taken with the same
// K_p,d as the soil's weight. The utilisation is E_d / R_d, E_d =
// gamma_G G_k + gamma_Q Q_k; the combination with the largest governs
// (with no action given: the smallest K_p,d / (gamma_G gamma_R;e), the
// resistance per unit of factored permanent action).
// Wall friction, either delta_d = k phi_cv,d with phi_cv,d the factored
// critical angle (k = 2/3 for precast concrete or steel sheet piling, 1 for
// concrete cast against the soil; EN 1997-1, 9.5.1), or a characteristic
// delta_k factored like a strength, tan delta_d = tan delta_k /
// gamma_phi'; never above phi_d.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rampart::theory {

struct Ec7Combination {
  std::string name;        // "DA1-C1", "DA1-C2", "DA2", "DA3"
  double gamma_phi = 1.0;  // on tan phi'
  double gamma_G = 1.0;    // on unfavourable permanent actions
  double gamma_Q = 1.0;    // on unfavourable variable actions
  double gamma_Re = 1.0;   // on the earth resistance
};

// DA1-C1, DA1-C2, DA2, DA3 with the factors above.
std::vector<Ec7Combination> ec7_combinations();

// atan(tan(phi_k) / gamma_phi), degrees.
double design_friction_deg(double phi_k_deg, double gamma_phi);

// Where the design wall friction comes from.
struct DesignWallFriction {
  bool from_wall_type = true;  // delta_d = k phi_cv,d
  double k = 2.0 / 3.0;        // with from_wall_type
  double delta_k_deg = 0.0;    // otherwise: the characteristic delta
};

struct DesignKp {
  Ec7Combination factors;  // the combination's name and partial factors
  double phi_d = 0.0;      // deg, factored phi' (peak or critical, as given)
  double delta_d = 0.0;    // deg
  double rankine = 0.0, coulomb = 0.0, powrie = 0.0, sokolovskii = 0.0;
  double dlo = 0.0;  // 0 when no DLO was given
};

// Design K_p of each combination for strength phi_k, critical angle
// phi_cv and the wall friction; `dlo` (optional) returns the DLO's K_p for
// (phi_d, delta_d) in degrees.
std::vector<DesignKp> design_passive_coefficients(
    double phi_k_deg, double phi_cv_deg, const DesignWallFriction& friction,
    const std::function<double(double, double)>& dlo = {});

// The same with delta_d = k phi_cv,d.
std::vector<DesignKp> design_passive_coefficients(
    double phi_k_deg, double phi_cv_deg, double k,
    const std::function<double(double, double)>& dlo = {});

// A design row's K_p of one method ("rankine", "coulomb", "powrie",
// "sokolovskii", "dlo"); std::invalid_argument for another name.
double design_k(const DesignKp& row, const std::string& method);

// Index of the governing combination with no action given: the smallest
// K_p,d / (gamma_G gamma_R;e) of the chosen method.
int governing_combination(const std::vector<DesignKp>& rows,
                          const std::string& method);

// The retained side of the wall, in kN and m.
struct DesignGeometry {
  double height = 0.0;       // m, the passive soil's depth at the wall
  double unit_weight = 0.0;  // kN/m3
  double surcharge = 0.0;    // kPa on the passive surface
};

// The design passive force R_d = K (gamma H^2 / 2 + q H) / gamma_R;e
// (kN/m, normal to the wall) and the height of its line of action above
// the toe, (gamma H^2 / 2 . H / 3 + q H . H / 2) / (gamma H^2 / 2 + q H).
struct PassiveForce {
  double force = 0.0;      // kN/m
  double lever_arm = 0.0;  // m
};
PassiveForce design_passive_force(double K, const DesignGeometry& g,
                                  double gamma_Re);

// The characteristic action pushing the wall into the soil, kN/m.
struct DesignAction {
  double permanent = 0.0;
  double variable = 0.0;
};

// E_d = gamma_G G_k + gamma_Q Q_k, kN/m.
double design_effect(const DesignAction& a, const Ec7Combination& c);

// Index of the combination with the largest utilisation E_d / R_d of the
// chosen method.
int governing_by_utilisation(const std::vector<DesignKp>& rows,
                             const std::string& method, const DesignGeometry& g,
                             const DesignAction& a);

}  // namespace rampart::theory
