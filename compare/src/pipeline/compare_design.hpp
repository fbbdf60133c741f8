// The Eurocode 7 design check of a comparison's passive wall
// (theory/design_check.hpp) as summary.json's "design_check": per wall
// kind, each combination's factors, design strengths, K_p,d, design force
// and lever arm of every method, and with a design action the utilisation;
// the DEM's K set against the governing design K. Private to compare/.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/statistics.hpp"

namespace rampart::compare {

struct DesignInputs {
  double phi_peak = 0, phi_crit = 0;    // deg, the characteristic strengths
  double wall_delta = 0;                // deg, atan(wall.friction)
  double mobilised_delta = 0;           // deg, the DEM's at critical state
  double dem_height = 0;                // m, the DEM's H0
  MeanInterval k_peak, k_crit, k_half;  // the DEM's
  // The DLO's K_p at (phi_d, delta_d) in degrees; NaN when it failed.
  std::function<double(double, double)> dlo_K;
};

// The walls the case asks for (design.delta_from: two EC7 wall kinds, or
// the case's wall, or the DEM's mobilised friction), each as an object:
// wall, delta_from, k (wall kinds), the geometry used and which parts of it
// were assumed ("assumed": a list of "delta", "height", "unit_weight"),
// combinations, governing, governed_by, design_K_per_unit_action and the
// DEM's ratios to it.
nlohmann::json design_check_json(const Case& c, const DesignInputs& in);

}  // namespace rampart::compare
