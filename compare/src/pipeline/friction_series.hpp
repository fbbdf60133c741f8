// The K - tan(delta) series of a comparison: the DEM wall at several wall
// frictions (and in conditions A and B), each with its DLO at phi_crit and
// the mobilised delta, against the theories' curves. Private to compare/.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/compare/core/statistics.hpp"
#include "rampart/compare/figures/plot.hpp"

namespace rampart::compare {

struct FrictionSeriesPoint {
  std::string condition;     // "A" | "B"
  double wall_friction = 0;  // tan(delta_w), the wall's local friction
  // The friction of a wall-particle contact: Box2D mixes the two bodies'
  // local frictions as sqrt(tan(delta_w) mu_particles) (b2MixFriction), the
  // most any contact on the wall can mobilise.
  double contact_friction = 0;
  // Over the DEM seeds: K at peak with tan(delta) mobilised at that peak,
  // and K at critical state with tan(delta) mobilised there.
  MeanInterval k_peak, tan_delta_peak, k_critical, tan_delta_critical;
  double dlo_K = 0;  // phi_crit, delta = atan(tan_delta_critical); NaN: none
};

// K against the mobilised tan(delta): DEM peak and critical points with
// their 95 % intervals per condition, the DLO points, and the Rankine,
// Coulomb, Powrie and Sokolovskii curves at phi_crit over 0 <= delta <=
// phi_crit.
Plot k_vs_tan_delta_plot(const std::vector<FrictionSeriesPoint>& points,
                         double phi_crit_deg, bool passive);

// The mobilised tan(delta) (peak and critical) against the wall's local
// friction tan(delta_w), with the 1:1 line, the contact friction
// sqrt(tan(delta_w) particle_friction) and tan(phi_crit).
Plot delta_vs_wall_friction_plot(const std::vector<FrictionSeriesPoint>& points,
                                 double phi_crit_deg, double particle_friction);

// One row per point (the file friction_series.csv) and the same as JSON.
std::string friction_series_csv(const std::vector<FrictionSeriesPoint>& points);
nlohmann::json friction_series_json(
    const std::vector<FrictionSeriesPoint>& points);

}  // namespace rampart::compare
