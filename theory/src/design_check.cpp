#include "rampart/theory/design_check.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rampart/theory/characteristics.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::theory {

std::vector<Ec7Combination> da1_combinations() {
  return {{"DA1-C1", 1.0, 1.35}, {"DA1-C2", 1.25, 1.0}};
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
    double phi_k, double phi_cv, double k,
    const std::function<double(double, double)>& dlo) {
  std::vector<DesignKp> out;
  for (const Ec7Combination& c : da1_combinations()) {
    DesignKp d;
    d.combination = c.name;
    d.gamma_G = c.gamma_G;
    d.phi_d = design_friction_deg(phi_k, c.gamma_phi);
    // delta may not exceed the strength it is set against.
    d.delta_d = std::min(k * design_friction_deg(phi_cv, c.gamma_phi), d.phi_d);
    d.rankine = rankine(d.phi_d).Kp;
    d.coulomb = coulomb(d.phi_d, d.delta_d).Kp;
    d.powrie = powrie(d.phi_d, d.delta_d).Kp;
    const CharacteristicsResult m = sokolovskii(d.phi_d, d.delta_d, true);
    if (!m.ok) throw std::runtime_error(m.message);
    d.sokolovskii = m.K;
    if (dlo) d.dlo = dlo(d.phi_d, d.delta_d);
    out.push_back(d);
  }
  return out;
}

int governing_combination(const std::vector<DesignKp>& rows,
                          const std::string& method) {
  int best = -1;
  double lowest = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DesignKp& d = rows[i];
    double v = method == "rankine"       ? d.rankine
               : method == "coulomb"     ? d.coulomb
               : method == "powrie"      ? d.powrie
               : method == "sokolovskii" ? d.sokolovskii
               : method == "dlo"         ? d.dlo
                                         : NAN;
    if (!std::isfinite(v))
      throw std::invalid_argument("unknown method " + method);
    v /= d.gamma_G;
    if (best < 0 || v < lowest) {
      best = static_cast<int>(i);
      lowest = v;
    }
  }
  return best;
}

}  // namespace rampart::theory
