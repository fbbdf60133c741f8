#include "pipeline/friction_series.hpp"

#include <cmath>

#include "rampart/base/angles.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/theory/characteristics.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::compare {
namespace {

using nlohmann::json;

constexpr Colour kConditionA{0.12, 0.47, 0.71}, kConditionB{0.85, 0.37, 0.01};

Colour condition_colour(const std::string& c) {
  return c == "A" ? kConditionA : kConditionB;
}

// Markers of one DEM measure (x and y intervals) in one condition.
PlotSeries dem_series(const std::vector<FrictionSeriesPoint>& points,
                      const std::string& condition, const std::string& label,
                      MeanInterval FrictionSeriesPoint::*x,
                      MeanInterval FrictionSeriesPoint::*y, Marker marker) {
  PlotSeries s;
  s.label = label;
  s.line = false;
  s.marker = marker;
  s.colour = condition_colour(condition);
  for (const FrictionSeriesPoint& p : points) {
    if (p.condition != condition) continue;
    s.x.push_back((p.*x).mean);
    s.y.push_back((p.*y).mean);
    s.y_low.push_back((p.*y).band_low());
    s.y_high.push_back((p.*y).band_high());
  }
  return s;
}

bool has_condition(const std::vector<FrictionSeriesPoint>& points,
                   const std::string& condition) {
  for (const FrictionSeriesPoint& p : points)
    if (p.condition == condition) return true;
  return false;
}

}  // namespace

Plot k_vs_tan_delta_plot(const std::vector<FrictionSeriesPoint>& points,
                         double phi_crit_deg, bool passive) {
  Plot plot;
  plot.title = std::string(passive ? "Passive" : "Active") +
               " K against the mobilised wall friction";
  plot.x_label = "tan delta (mobilised at the wall)";
  plot.y_label = "K = 2P / (gamma H^2)";
  plot.x_from_zero = true;
  plot.legend_left = passive;
  // The theories at phi_crit over 0 <= delta <= phi_crit.
  const int samples = 24;
  PlotSeries coulomb_s, powrie_s, soko_s;
  for (int i = 0; i <= samples; ++i) {
    const double delta = phi_crit_deg * i / samples;
    const double t = std::tan(rad(delta));
    const theory::EarthPressure co = theory::coulomb(phi_crit_deg, delta),
                                po = theory::powrie(phi_crit_deg, delta);
    const theory::CharacteristicsResult so =
        theory::sokolovskii(phi_crit_deg, delta, passive, {100, 50});
    coulomb_s.x.push_back(t);
    coulomb_s.y.push_back(passive ? co.Kp : co.Ka);
    powrie_s.x.push_back(t);
    powrie_s.y.push_back(passive ? po.Kp : po.Ka);
    soko_s.x.push_back(t);
    soko_s.y.push_back(so.ok ? so.K : NAN);
  }
  char phi[32];
  std::snprintf(phi, sizeof phi, " (phi_crit %.1f)", phi_crit_deg);
  coulomb_s.label = std::string("Coulomb") + phi;
  coulomb_s.colour = {0.46, 0.44, 0.70};
  coulomb_s.dashed = true;
  powrie_s.label = std::string("Powrie") + phi;
  powrie_s.colour = {0.11, 0.62, 0.47};
  powrie_s.dashed = true;
  soko_s.label = std::string("Sokolovskii") + phi;
  soko_s.colour = {0.2, 0.2, 0.2};
  plot.series = {coulomb_s, powrie_s, soko_s};
  const theory::EarthPressure r = theory::rankine(phi_crit_deg);
  plot.levels.push_back({"Rankine", passive ? r.Kp : r.Ka, {0.6, 0.6, 0.6}});
  for (const std::string c : {"A", "B"}) {
    if (!has_condition(points, c)) continue;
    plot.series.push_back(dem_series(
        points, c, "DEM " + c + " peak", &FrictionSeriesPoint::tan_delta_peak,
        &FrictionSeriesPoint::k_peak, Marker::kRing));
    plot.series.push_back(dem_series(points, c, "DEM " + c + " critical",
                                     &FrictionSeriesPoint::tan_delta_critical,
                                     &FrictionSeriesPoint::k_critical,
                                     Marker::kDisc));
    PlotSeries dlo;
    dlo.label = "DLO " + c + " (phi_crit)";
    dlo.line = false;
    dlo.marker = Marker::kTriangle;
    dlo.colour = condition_colour(c);
    for (const FrictionSeriesPoint& p : points)
      if (p.condition == c) {
        dlo.x.push_back(p.tan_delta_critical.mean);
        dlo.y.push_back(p.dlo_K);
      }
    plot.series.push_back(std::move(dlo));
  }
  return plot;
}

Plot delta_vs_wall_friction_plot(const std::vector<FrictionSeriesPoint>& points,
                                 double phi_crit_deg,
                                 double particle_friction) {
  Plot plot;
  plot.title = "Mobilised against local wall friction";
  plot.x_label = "tan delta_w (the wall's local friction)";
  plot.y_label = "tan delta (mobilised)";
  plot.x_from_zero = true;
  plot.legend_left = true;
  double top = 0;
  for (const FrictionSeriesPoint& p : points)
    top = std::max(top, p.wall_friction);
  PlotSeries one;
  one.label = "tan delta = tan delta_w";
  one.x = {0.0, std::max(1.1 * top, 0.1)};
  one.y = one.x;
  one.colour = {0.6, 0.6, 0.6};
  one.dashed = true;
  plot.series.push_back(one);
  PlotSeries mixed;
  mixed.label = "contact friction sqrt(tan delta_w mu)";
  for (int i = 0; i <= 40; ++i) {
    const double x = one.x[1] * i / 40.0;
    mixed.x.push_back(x);
    mixed.y.push_back(std::sqrt(x * particle_friction));
  }
  mixed.colour = {0.2, 0.2, 0.2};
  mixed.width = 1.0;
  plot.series.push_back(mixed);
  char label[48];
  std::snprintf(label, sizeof label, "tan phi_crit %.3f",
                std::tan(rad(phi_crit_deg)));
  plot.levels.push_back({label, std::tan(rad(phi_crit_deg)), {0.3, 0.3, 0.3}});
  for (const std::string c : {"A", "B"}) {
    if (!has_condition(points, c)) continue;
    for (bool peak : {true, false}) {
      PlotSeries s;
      s.label = "DEM " + c + (peak ? " peak" : " critical");
      s.line = false;
      s.marker = peak ? Marker::kRing : Marker::kDisc;
      s.colour = condition_colour(c);
      for (const FrictionSeriesPoint& p : points) {
        if (p.condition != c) continue;
        const MeanInterval& m = peak ? p.tan_delta_peak : p.tan_delta_critical;
        s.x.push_back(p.wall_friction);
        s.y.push_back(m.mean);
        s.y_low.push_back(m.band_low());
        s.y_high.push_back(m.band_high());
      }
      plot.series.push_back(std::move(s));
    }
  }
  return plot;
}

std::string friction_series_csv(
    const std::vector<FrictionSeriesPoint>& points) {
  std::string csv = csv_line(csv_header(
      {"condition", "wall_friction", "contact_friction", "seeds", "K_peak",
       "K_peak_ci95_low", "K_peak_ci95_high", "tan_delta_peak", "K_critical",
       "K_critical_ci95_low", "K_critical_ci95_high", "tan_delta_critical",
       "tan_delta_critical_ci95_low", "tan_delta_critical_ci95_high",
       "DLO_K_phi_crit"}));
  for (const FrictionSeriesPoint& p : points) {
    const double numbers[] = {p.wall_friction,
                              p.contact_friction,
                              static_cast<double>(p.k_peak.n),
                              p.k_peak.mean,
                              p.k_peak.low(),
                              p.k_peak.high(),
                              p.tan_delta_peak.mean,
                              p.k_critical.mean,
                              p.k_critical.low(),
                              p.k_critical.high(),
                              p.tan_delta_critical.mean,
                              p.tan_delta_critical.low(),
                              p.tan_delta_critical.high(),
                              p.dlo_K};
    std::vector<std::string> cells = {p.condition};
    for (double v : numbers) cells.push_back(format_number(v));
    csv += csv_line(cells);
  }
  return csv;
}

json friction_series_json(const std::vector<FrictionSeriesPoint>& points) {
  json out = json::array();
  for (const FrictionSeriesPoint& p : points) {
    json j = {{"condition", p.condition},
              {"wall_friction", p.wall_friction},
              {"contact_friction", p.contact_friction},
              {"K_peak", interval_json(p.k_peak)},
              {"tan_delta_peak", interval_json(p.tan_delta_peak)},
              {"K_critical", interval_json(p.k_critical)},
              {"tan_delta_critical", interval_json(p.tan_delta_critical)}};
    // NaN exactly when that DLO failed (a succeeded one is finite).
    set_result(j, "DLO_K_phi_crit", p.dlo_K, std::isnan(p.dlo_K),
               "the DLO of this configuration failed (dlo_failures)");
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace rampart::compare
