#include "rampart/theory/design_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rampart/theory/characteristics.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::theory {

std::vector<Ec7Combination> ec7_combinations() {
  return {{"DA1-C1", 1.0, 1.35, 1.5, 1.0},
          {"DA1-C2", 1.25, 1.0, 1.3, 1.0},
          {"DA2", 1.0, 1.35, 1.5, 1.4},
          {"DA3", 1.25, 1.35, 1.5, 1.0}};
}

double design_friction_deg(double phi_k_deg, double gamma_phi) {
  // The one conversion not done by rad() and deg(): those round
  // x * pi / 180 and x * 180 / pi, this x * (pi / 180) and x / (pi / 180),
  // and the reported design values (phi_d, delta_d and the K_p and ratios
  // built on them) would move in their last digits.
  const double r = std::numbers::pi / 180.0;
  return std::atan(std::tan(phi_k_deg * r) / gamma_phi) / r;
}

std::vector<DesignKp> design_passive_coefficients(
    double phi_k, double phi_cv, const DesignWallFriction& friction,
    const std::function<double(double, double)>& dlo) {
  std::vector<DesignKp> out;
  for (const Ec7Combination& c : ec7_combinations()) {
    DesignKp d;
    d.factors = c;
    d.phi_d = design_friction_deg(phi_k, c.gamma_phi);
    const double delta =
        friction.from_wall_type
            ? friction.k * design_friction_deg(phi_cv, c.gamma_phi)
            : design_friction_deg(friction.delta_k_deg, c.gamma_phi);
    // delta may not exceed the strength it is set against.
    d.delta_d = std::min(delta, d.phi_d);
    d.rankine = rankine(d.phi_d).Kp;
    d.coulomb = coulomb(d.phi_d, d.delta_d).Kp;
    d.powrie = powrie(d.phi_d, d.delta_d).Kp;
    const CharacteristicsResult m = sokolovskii(d.phi_d, d.delta_d, true);
    if (!m.ok) throw std::runtime_error(m.message);
    d.sokolovskii = m.K;
    // DA2 and DA3 share DA1's design strengths: one DLO per pair.
    if (dlo) {
      const auto same =
          std::find_if(out.begin(), out.end(), [&](const auto& e) {
            return e.phi_d == d.phi_d && e.delta_d == d.delta_d;
          });
      d.dlo = same != out.end() ? same->dlo : dlo(d.phi_d, d.delta_d);
    }
    out.push_back(d);
  }
  return out;
}

std::vector<DesignKp> design_passive_coefficients(
    double phi_k, double phi_cv, double k,
    const std::function<double(double, double)>& dlo) {
  DesignWallFriction f;
  f.k = k;
  return design_passive_coefficients(phi_k, phi_cv, f, dlo);
}

double design_k(const DesignKp& d, const std::string& method) {
  if (method == "rankine") return d.rankine;
  if (method == "coulomb") return d.coulomb;
  if (method == "powrie") return d.powrie;
  if (method == "sokolovskii") return d.sokolovskii;
  if (method == "dlo") return d.dlo;
  throw std::invalid_argument("unknown method " + method);
}

int governing_combination(const std::vector<DesignKp>& rows,
                          const std::string& method) {
  int best = -1;
  double lowest = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DesignKp& d = rows[i];
    const double v =
        design_k(d, method) / (d.factors.gamma_G * d.factors.gamma_Re);
    if (best < 0 || v < lowest) {
      best = static_cast<int>(i);
      lowest = v;
    }
  }
  return best;
}

PassiveForce design_passive_force(double K, const DesignGeometry& g,
                                  double gamma_Re) {
  const double weight = 0.5 * g.unit_weight * g.height * g.height;
  const double surcharge = g.surcharge * g.height;
  PassiveForce f;
  f.force = K * (weight + surcharge) / gamma_Re;
  f.lever_arm = weight + surcharge > 0.0
                    ? (weight * g.height / 3.0 + surcharge * g.height / 2.0) /
                          (weight + surcharge)
                    : 0.0;
  return f;
}

double design_effect(const DesignAction& a, const Ec7Combination& c) {
  return c.gamma_G * a.permanent + c.gamma_Q * a.variable;
}

int governing_by_utilisation(const std::vector<DesignKp>& rows,
                             const std::string& method, const DesignGeometry& g,
                             const DesignAction& a) {
  int best = -1;
  double highest = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double r = design_passive_force(design_k(rows[i], method), g,
                                          rows[i].factors.gamma_Re)
                         .force;
    const double u = design_effect(a, rows[i].factors) / r;
    if (best < 0 || u > highest) {
      best = static_cast<int>(i);
      highest = u;
    }
  }
  return best;
}

}  // namespace rampart::theory
