#include "pipeline/dem_seeds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>

#include "pipeline/finished_run.hpp"
#include "rampart/base/angles.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The seed's curve, and the wall friction mobilised at its peak: T/P of
// the row of the largest interval-mean K (nullopt without such a row).
std::optional<double> read_curve(const fs::path& series, DemCurve& curve) {
  const std::optional<CsvTable> table = read_csv_file(series);
  auto columns = numeric_columns(table ? *table : CsvTable{},
                                 {"d_over_H", "K_mean", "P_mean", "T_mean"});
  const std::vector<double>& k = columns["K_mean"];
  const std::vector<double>& p = columns["P_mean"];
  const std::vector<double>& t = columns["T_mean"];
  std::size_t at = 0;
  for (std::size_t i = 1; i < k.size(); ++i)
    if (std::isfinite(k[i]) && !(k[i] <= k[at])) at = i;
  std::optional<double> tan_peak;
  if (!k.empty() && p[at] > 0) tan_peak = t[at] / p[at];
  curve.d_over_h = std::move(columns["d_over_H"]);
  curve.k = std::move(columns["K_mean"]);
  return tan_peak;
}

}  // namespace

std::vector<WallConfig> wall_configurations(const Case& c, const fs::path& dir,
                                            int seeds) {
  const std::string own = c.get_string("wall.condition");
  std::vector<std::string> conditions = {own};
  if (c.get_string("compare.conditions") == "both")
    conditions.push_back(own == "A" ? "B" : "A");
  const double own_friction = c.get_double("wall.friction");
  std::vector<double> frictions = c.get_doubles("compare.wall_frictions");
  frictions.push_back(own_friction);
  std::sort(frictions.begin(), frictions.end());
  frictions.erase(std::unique(frictions.begin(), frictions.end()),
                  frictions.end());
  const std::int64_t seed0 = c.get_int("scene.seed");
  auto seed_dirs = [&](const fs::path& base) {
    std::vector<fs::path> out;
    for (int i = 0; i < seeds; ++i)
      out.push_back(base / ("seed_" + std::to_string(seed0 + i)));
    return out;
  };
  std::vector<WallConfig> out = {{own, own_friction, seed_dirs(dir / "dem")}};
  for (const std::string& condition : conditions)
    for (double f : frictions)
      if (condition != own || f != own_friction)
        out.push_back({condition, f,
                       seed_dirs(dir / "friction_series" /
                                 (condition + "_tanw_" + format_number(f)))});
  return out;
}

Case configuration_case(const Case& c, const WallConfig& w) {
  Case out = c;
  out.set("wall.condition", w.condition);
  out.set("wall.friction", w.wall_friction);
  return out;
}

DemStats read_dem_stats(const std::vector<fs::path>& seed_dirs) {
  std::vector<double> k_peak, k_crit, k_half, delta_mob, h0, width, dh_peak,
      tan_peak, tan_crit;
  DemStats out;
  for (const fs::path& d : seed_dirs) {
    const json s = required_json(d / "summary.json");
    k_peak.push_back(s.at("K_peak").get<double>());
    k_crit.push_back(s.at("K_critical").get<double>());
    if (s.at("K_at_0.5pct").is_number())
      k_half.push_back(s.at("K_at_0.5pct").get<double>());
    delta_mob.push_back(s.at("delta_mobilised_critical").get<double>());
    tan_crit.push_back(std::tan(rad(delta_mob.back())));
    h0.push_back(s.at("H0").get<double>());
    width.push_back(s.at("W").get<double>());
    dh_peak.push_back(s.at("d_over_H_at_peak").get<double>());
    out.particle_size = s.at("particle_size").get<double>();
    out.particles += s.at("particles").get<int>();
    out.seconds += s.at("seconds").get<double>();
    out.inertial_numbers.push_back(s.value("inertial_number", 0.0));
    DemCurve curve;
    if (const auto tan = read_curve(d / "series.csv", curve))
      tan_peak.push_back(*tan);
    out.curves.push_back(std::move(curve));
  }
  out.k_peak = positive_mean_interval(k_peak);
  out.k_crit = positive_mean_interval(k_crit);
  out.k_half = positive_mean_interval(k_half);
  out.delta_mob = mean_interval(delta_mob);
  out.dh_peak = positive_mean_interval(dh_peak);
  out.tan_delta_peak = mean_interval(tan_peak);
  out.tan_delta_crit = mean_interval(tan_crit);
  out.H0 = mean_interval(h0).mean;
  out.W = mean_interval(width).mean;
  return out;
}

}  // namespace rampart::compare
