#include "rampart/compare/pipeline/compare_job.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/friction_series.hpp"
#include "rampart/base/angles.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/statistics.hpp"
#include "rampart/compare/core/worker_pool.hpp"
#include "rampart/compare/figures/field_maps.hpp"
#include "rampart/compare/figures/particle_map.hpp"
#include "rampart/compare/figures/plot.hpp"
#include "rampart/compare/figures/report.hpp"
#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/jobs/strength_source.hpp"
#include "rampart/dlo/dlo.hpp"
#include "rampart/theory/characteristics.hpp"
#include "rampart/theory/design_check.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json required_json(const fs::path& p) {
  std::optional<json> j = read_json_file(p);
  if (!j)
    throw OutputError(p.string() +
                      ": missing or unreadable after its run finished");
  return *j;
}

// Named columns of a numeric CSV written by CsvWriter.
std::map<std::string, std::vector<double>> read_columns(
    const fs::path& p, const std::vector<std::string>& names) {
  std::ifstream in(p);
  std::string line;
  std::map<std::string, std::vector<double>> out;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  std::vector<int> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    index.push_back(it == header.end() ? -1
                                       : static_cast<int>(it - header.begin()));
  }
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream r(line);
    for (std::string f; std::getline(r, f, ',');) cells.push_back(f);
    for (std::size_t k = 0; k < names.size(); ++k)
      out[names[k]].push_back(
          index[k] >= 0 && index[k] < (int)cells.size()
              ? std::strtod(cells[index[k]].c_str(), nullptr)
              : NAN);
  }
  return out;
}

void throw_outcome(const std::string& what, const TaskOutcome& o) {
  throw Error(static_cast<ExitCode>(o.exit_code == 0 ? 1 : o.exit_code),
              what + ": " + o.message);
}

struct PhiDelta {
  std::string phi_from, delta_from;
  double phi = 0, delta = 0;
  bool capped = false;
};

std::string display_name(const std::string& method) {
  if (method == "dlo") return "DLO";
  if (method == "sokolovskii") return "Sokolovskii";
  if (method == "powrie") return "Powrie";
  if (method == "coulomb") return "Coulomb";
  return "Rankine";
}

// One DEM wall configuration of the comparison: the case's own (condition,
// wall friction) or a point of the K - tan(delta) series.
struct WallConfig {
  std::string condition;  // "A" | "B"
  double wall_friction = 0;
  std::vector<fs::path> seed_dirs;  // one run per seed
};

// The case's own configuration first (in DIR/dem; every figure but the
// friction series comes from it), then the other wall frictions of
// compare.wall_frictions and, with compare.conditions = "both", the other
// condition (in DIR/friction_series/<condition>_tanw_<friction>).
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

// The DEM figures of one configuration over its seeds.
struct DemStats {
  MeanInterval k_peak, k_crit, k_half, delta_mob, dh_peak;
  MeanInterval tan_delta_peak, tan_delta_crit;
  double H0 = 0, W = 0, particle_size = 0, seconds = 0;
  int particles = 0;
  std::vector<std::map<std::string, std::vector<double>>> series;
};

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
    auto columns = read_columns(d / "series.csv",
                                {"d_over_H", "K_mean", "P_mean", "T_mean"});
    // The friction mobilised at the peak: T/P of the row of the largest
    // interval-mean K.
    const std::vector<double>& k = columns["K_mean"];
    std::size_t at = 0;
    for (std::size_t i = 1; i < k.size(); ++i)
      if (std::isfinite(k[i]) && !(k[i] <= k[at])) at = i;
    if (!k.empty() && columns["P_mean"][at] > 0)
      tan_peak.push_back(columns["T_mean"][at] / columns["P_mean"][at]);
    out.series.push_back(std::move(columns));
  }
  out.k_peak = mean_interval(k_peak);
  out.k_crit = mean_interval(k_crit);
  out.k_half = mean_interval(k_half);
  out.delta_mob = mean_interval(delta_mob);
  out.dh_peak = mean_interval(dh_peak);
  out.tan_delta_peak = mean_interval(tan_peak);
  out.tan_delta_crit = mean_interval(tan_crit);
  out.H0 = mean_interval(h0).mean;
  out.W = mean_interval(width).mean;
  return out;
}

Colour colour(int k) {
  static const Colour palette[] = {{0.85, 0.37, 0.01}, {0.11, 0.62, 0.47},
                                   {0.46, 0.44, 0.70}, {0.91, 0.16, 0.54},
                                   {0.40, 0.65, 0.12}, {0.90, 0.67, 0.01},
                                   {0.12, 0.47, 0.71}};
  return palette[k % 7];
}

}  // namespace

json run_compare_job(const Case& input, const fs::path& dir,
                     const CompareRunOptions& options) {
  Case c = input;
  c.set("scene.kind", std::string("compare"));
  // Invalid input stops here, before any output exists.
  const dem::WallSceneOptions wall = dem_wall_options(c);
  const bool from_biaxial = c.get_string("compare.phi_source") == "biaxial";
  if (from_biaxial) (void)dem_biaxial_options(biaxial_case_for(c));
  const int seeds = static_cast<int>(c.get_int("compare.seeds"));
  const bool passive = wall.wall.mode == dem::WallMode::kPassive;
  const fs::path cache = options.cache.empty() ? dir / "cache" : options.cache;
  prepare_output_dir(dir);
  write_resolved_case(dir, c);

  // strength + dem, in parallel processes.
  std::vector<std::function<void()>> tasks;
  std::vector<std::string> task_names;
  const bool strength_cached = from_biaxial && has_cached_biaxial(c, cache);
  if (from_biaxial) {
    tasks.push_back([&] { (void)cached_biaxial_summary(c, cache); });
    task_names.push_back("biaxial test");
  }
  const std::int64_t seed0 = c.get_int("scene.seed");
  const std::vector<WallConfig> configs = wall_configurations(c, dir, seeds);
  for (const WallConfig& config : configs)
    for (int i = 0; i < seeds; ++i) {
      const std::int64_t seed = seed0 + i;
      tasks.push_back([w = configuration_case(c, config), seed,
                       d = config.seed_dirs[i]]() mutable {
        w.set("scene.kind", std::string("wall"));
        w.set("scene.seed", seed);
        (void)run_dem_wall_job(w, d);
      });
      task_names.push_back("DEM wall, " +
                           fs::relative(config.seed_dirs[i], dir).string());
    }
  const std::vector<fs::path>& seed_dirs = configs[0].seed_dirs;
  // An in-situ packing is also a set of rigid blocks: the block analysis
  // of each seed's packing (the very cells its DEM wall starts from).
  const bool in_situ = c.get_string("particles.shape") == "voronoi" &&
                       c.get_string("packing.method") == "in_situ";
  std::vector<fs::path> block_dirs;
  if (in_situ)
    for (int i = 0; i < seeds; ++i) {
      const std::int64_t seed = seed0 + i;
      block_dirs.push_back(dir / "blocks" / ("seed_" + std::to_string(seed)));
      tasks.push_back([&c, seed, d = block_dirs.back()] {
        Case b = c;
        b.set("scene.kind", std::string("dlo-blocks"));
        b.set("scene.seed", seed);
        (void)run_dlo_blocks_job(b, d);
      });
      task_names.push_back("block analysis, " +
                           block_dirs.back().filename().string());
    }
  const auto outcomes = run_in_processes(tasks, options.jobs);
  for (std::size_t k = 0; k < outcomes.size(); ++k)
    if (outcomes[k].exit_code != 0) throw_outcome(task_names[k], outcomes[k]);

  json strength;
  double phi_peak = c.get_double("compare.phi"), phi_crit = phi_peak;
  if (from_biaxial) {
    const json b = cached_biaxial_summary(c, cache);
    phi_peak = b.at("phi_peak_deg").get<double>();
    phi_crit = b.at("phi_crit_deg").get<double>();
    strength = {
        {"source", "biaxial"},
        {"phi_peak_deg", phi_peak},
        {"phi_crit_deg", phi_crit},
        {"critical_state_reached", b.value("critical_state_reached", false)},
        {"axial_strain_at_peak", b.value("axial_strain_at_peak", 0.0)},
        {"void_ratio_initial", b.value("void_ratio_initial", 0.0)},
        {"particles", b.value("particles", 0)},
        {"run", (cache / biaxial_content_hash(c)).string()},
        {"reused", strength_cached}};
  } else {
    strength = {{"source", "value"},
                {"phi_peak_deg", phi_peak},
                {"phi_crit_deg", phi_crit}};
  }

  // DEM statistics over the seeds, per configuration.
  std::vector<DemStats> stats;
  for (const WallConfig& config : configs)
    stats.push_back(read_dem_stats(config.seed_dirs));
  const DemStats& own = stats[0];
  const MeanInterval &m_peak = own.k_peak, &m_crit = own.k_crit,
                     &m_half = own.k_half, &m_delta = own.delta_mob;
  const double H0 = own.H0, W = own.W, particle_size = own.particle_size;
  double dem_seconds = 0;
  for (const DemStats& st : stats) dem_seconds += st.seconds;
  json dem_summary = {
      {"seeds", seeds},
      {"K_peak", interval_json(m_peak)},
      {"K_critical", interval_json(m_crit)},
      {"K_at_0.5pct", interval_json(m_half)},
      {"delta_mobilised_critical", interval_json(m_delta)},
      {"d_over_H_at_peak", interval_json(own.dh_peak)},
      {"H0", H0},
      {"W", W},
      {"particle_size", particle_size},
      {"particles_per_seed", own.particles / std::max(1, seeds)},
      {"configurations", configs.size()},
      {"seconds", dem_seconds}};

  // The (phi, delta) pairs every model is evaluated at.
  const double delta_w = deg(std::atan(c.get_double("wall.friction")));
  const double delta_m = std::max(0.0, m_delta.mean);
  std::vector<PhiDelta> pairs;
  for (const auto& [pf, pv] : std::vector<std::pair<std::string, double>>{
           {"crit", phi_crit}, {"peak", phi_peak}})
    for (const auto& [df, dv] : std::vector<std::pair<std::string, double>>{
             {"mobilised", delta_m}, {"wall", delta_w}}) {
      PhiDelta q{pf, df, pv, std::min(dv, pv), dv > pv};
      pairs.push_back(q);
    }

  // dlo, in parallel processes.
  // The DLO lattice needs commensurate vertex coordinates: the DEM's
  // height and width are rounded to a quarter particle size.
  const double quarter = 0.25 * particle_size;
  auto rounded = [&](double v) {
    return std::max(quarter, std::round(v / quarter) * quarter);
  };
  dem_summary["dlo_height"] = rounded(H0);
  dem_summary["dlo_width"] = rounded(W);
  // The DLO of configuration k's geometry.
  auto dlo_case_of = [&](std::size_t k, double phi, double delta) {
    Case d = dlo_wall_case_for(configuration_case(c, configs[k]), phi, delta);
    d.set("dlo.height", rounded(stats[k].H0));
    d.set("dlo.width", rounded(stats[k].W));
    if (configs[k].condition == "B") d.set("dlo.raise", 5.0 * particle_size);
    return d;
  };
  auto dlo_case = [&](double phi, double delta) {
    return dlo_case_of(0, phi, delta);
  };
  std::vector<std::function<void()>> dlo_tasks;
  std::vector<fs::path> dlo_dirs;
  for (const PhiDelta& q : pairs) {
    dlo_dirs.push_back(dir / "dlo" /
                       ("phi_" + q.phi_from + "_delta_" + q.delta_from));
    dlo_tasks.push_back([&, q, d = dlo_dirs.back()] {
      (void)run_dlo_wall_job(dlo_case(q.phi, q.delta), d);
    });
  }
  // The friction series: each further configuration's DLO at phi_crit and
  // its own mobilised delta (the case's own is pairs[0]).
  for (std::size_t k = 1; k < configs.size(); ++k) {
    dlo_dirs.push_back(configs[k].seed_dirs[0].parent_path() /
                       "dlo_phi_crit_delta_mobilised");
    const double delta = std::max(0.0, stats[k].delta_mob.mean);
    dlo_tasks.push_back([&, k, delta, d = dlo_dirs.back()] {
      (void)run_dlo_wall_job(dlo_case_of(k, phi_crit, delta), d);
    });
  }
  // A DLO that fails (e.g. numerically, at a very high phi) is recorded
  // in its row and the comparison goes on with the other models; invalid
  // input still stops it.
  const auto dlo_outcomes = run_in_processes(dlo_tasks, options.jobs);
  json dlo_failures = json::array();
  for (std::size_t k = 0; k < dlo_outcomes.size(); ++k) {
    const std::string run = fs::relative(dlo_dirs[k], dir).string();
    if (dlo_outcomes[k].exit_code == 2)
      throw_outcome("DLO " + run, dlo_outcomes[k]);
    if (dlo_outcomes[k].exit_code != 0)
      dlo_failures.push_back({{"run", run},
                              {"exit_code", dlo_outcomes[k].exit_code},
                              {"message", dlo_outcomes[k].message}});
  }

  // Every model at every pair; ratios of the DEM to each.
  json rows = json::array();
  std::string csv =
      "method,phi_from,phi_deg,delta_from,delta_deg,delta_capped,K,"
      "DEM_K_peak_over_K,DEM_K_half_percent_over_K,DEM_K_critical_over_K\n";
  auto add_row = [&](const std::string& method, const PhiDelta& q, double K) {
    rows.push_back(
        {{"method", method},
         {"phi_from", q.phi_from},
         {"phi_deg", q.phi},
         {"delta_from", q.delta_from},
         {"delta_deg", q.delta},
         {"delta_capped", q.capped},
         {"K", K},
         {"DEM_K_peak_over_K", m_peak.mean / K},
         {"DEM_K_half_percent_over_K",
          std::isfinite(m_half.mean) ? json(m_half.mean / K) : json()},
         {"DEM_K_critical_over_K", m_crit.mean / K}});
    csv += method + "," + q.phi_from + "," + format_number(q.phi) + "," +
           q.delta_from + "," + format_number(q.delta) + "," +
           (q.capped ? "1" : "0") + "," + format_number(K) + "," +
           format_number(m_peak.mean / K) + "," +
           format_number(m_half.mean / K) + "," +
           format_number(m_crit.mean / K) + "\n";
  };
  // Figure levels: every model at phi_crit, and the DLO and the slip
  // lines at phi_peak, both with the mobilised delta.
  std::vector<std::pair<std::string, double>> levels;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PhiDelta& q = pairs[k];
    const double dlo_K =
        dlo_outcomes[k].exit_code == 0
            ? required_json(dlo_dirs[k] / "summary.json").at("K").get<double>()
            : NAN;
    const theory::EarthPressure r = theory::rankine(q.phi),
                                co = theory::coulomb(q.phi, q.delta),
                                po = theory::powrie(q.phi, q.delta);
    const theory::CharacteristicsResult so =
        theory::sokolovskii(q.phi, q.delta, passive);
    if (!so.ok) throw SolveError("characteristics: " + so.message);
    const std::map<std::string, double> ks = {
        {"dlo", dlo_K},
        {"rankine", passive ? r.Kp : r.Ka},
        {"coulomb", passive ? co.Kp : co.Ka},
        {"powrie", passive ? po.Kp : po.Ka},
        {"sokolovskii", so.K}};
    for (const auto& [method, K] : ks) {
      add_row(method, q, K);
      if (!std::isfinite(K)) continue;
      if (k == 0 || (k == 2 && (method == "dlo" || method == "sokolovskii")))
        levels.push_back(
            {display_name(method) + (k == 0 ? "|φ_crit" : "|φ_peak"), K});
    }
  }

  // The K - tan(delta) series over the configurations.
  std::vector<FrictionSeriesPoint> friction_points;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const std::size_t run = k == 0 ? 0 : pairs.size() + k - 1;
    FrictionSeriesPoint p;
    p.condition = configs[k].condition;
    p.wall_friction = configs[k].wall_friction;
    p.contact_friction = std::sqrt(configs[k].wall_friction *
                                   c.get_double("particles.friction"));
    p.k_peak = stats[k].k_peak;
    p.tan_delta_peak = stats[k].tan_delta_peak;
    p.k_critical = stats[k].k_crit;
    p.tan_delta_critical = stats[k].tan_delta_crit;
    p.dlo_K = dlo_outcomes[run].exit_code == 0
                  ? required_json(dlo_dirs[run] / "summary.json")
                        .at("K")
                        .get<double>()
                  : NAN;
    friction_points.push_back(std::move(p));
  }
  const Plot k_tan_plot =
      k_vs_tan_delta_plot(friction_points, phi_crit, passive);
  const Plot delta_plot = delta_vs_wall_friction_plot(
      friction_points, phi_crit, c.get_double("particles.friction"));
  write_plot(k_tan_plot, dir / "K_vs_tan_delta");
  write_plot(delta_plot, dir / "delta_vs_delta_w");

  json blocks;
  if (in_situ) {
    std::vector<double> kb;
    for (const fs::path& d : block_dirs)
      kb.push_back(required_json(d / "summary.json").at("K").get<double>());
    const MeanInterval m = mean_interval(kb);
    blocks = {{"K", interval_json(m)}, {"runs", kb.size()}};
    // The blocks' strength is the interface friction, not a soil phi.
    PhiDelta q{"interface", "wall",
               deg(std::atan(c.get_double("particles.friction"))), delta_w,
               false};
    add_row("blocks", q, m.mean);
    levels.push_back({"Blocks|(rigid, associative)", m.mean});
  }

  // design (passive resistance only).
  json design = json::array();
  if (passive) {
    const dlo::DloOptions dopt = dlo_solver_options(c);
    auto dlo_K = [&](double phi, double delta) {
      const Case d = dlo_case(phi, delta);
      const dlo::WallOptions w = dlo_wall_options(d);
      const dlo::DloResult r = dlo::solve_dlo(dlo::wall_problem(w), dopt);
      if (r.termination != dlo::LpTermination::kOptimal) {
        dlo_failures.push_back({{"run", "design"}, {"message", r.message}});
        return static_cast<double>(NAN);
      }
      return earth_pressure_coefficient(w, r.block_force);
    };
    for (const auto& [label, k] : std::vector<std::pair<std::string, double>>{
             {"precast or sheet pile (k = 2/3)", 2.0 / 3.0},
             {"cast in situ (k = 1)", 1.0}}) {
      const auto rows_k =
          theory::design_passive_coefficients(phi_peak, phi_crit, k, dlo_K);
      json combos = json::array();
      for (const theory::DesignKp& d : rows_k)
        combos.push_back({{"combination", d.combination},
                          {"phi_d", d.phi_d},
                          {"delta_d", d.delta_d},
                          {"gamma_G", d.gamma_G},
                          {"rankine", d.rankine},
                          {"coulomb", d.coulomb},
                          {"powrie", d.powrie},
                          {"sokolovskii", d.sokolovskii},
                          {"dlo", d.dlo}});
      const int g = theory::governing_combination(rows_k, "sokolovskii");
      const theory::DesignKp& gov = rows_k[g];
      const double design_K = gov.sokolovskii / gov.gamma_G;
      design.push_back(
          {{"wall", label},
           {"k", k},
           {"combinations", combos},
           {"governing", gov.combination},
           {"design_K_per_unit_action", design_K},
           {"DEM_K_half_percent_over_design",
            std::isfinite(m_half.mean) ? json(m_half.mean / design_K) : json()},
           {"DEM_K_peak_over_design", m_peak.mean / design_K},
           {"DEM_K_critical_over_design", m_crit.mean / design_K},
           {"DLO_over_sokolovskii", gov.dlo / gov.sokolovskii}});
    }
  }

  // Figure: K against d/H.
  Plot plot;
  plot.title = std::string(passive ? "Passive" : "Active") +
               " wall, condition " +
               dem::wall_condition_name(wall.wall.condition);
  plot.x_label = "wall displacement d/H";
  plot.y_label = "K = 2P / (gamma H^2)";
  for (std::size_t i = 0; i < own.series.size(); ++i) {
    auto columns = own.series[i];
    PlotSeries s;
    s.label = i == 0 ? "DEM (each seed)" : "";
    s.x = columns["d_over_H"];
    s.y = columns["K_mean"];
    s.colour = {0.25, 0.25, 0.25};
    s.width = 1.0;
    plot.series.push_back(std::move(s));
  }
  // Models that agree to 0.5 % share one line (a smooth wall makes every
  // theory Rankine).
  // Names are "Method|tag"; a merged line lists the methods, then the tag.
  struct Level {
    std::string methods, tag;
    double K;
  };
  std::vector<Level> merged;
  for (const auto& [name, K] : levels) {
    const std::string method = name.substr(0, name.find('|'));
    const std::string tag = name.substr(name.find('|') + 1);
    bool joined = false;
    for (Level& l : merged)
      if (l.tag == tag && std::abs(l.K - K) <= 0.005 * std::abs(K)) {
        l.methods += ", " + method;
        joined = true;
        break;
      }
    if (!joined) merged.push_back({method, tag, K});
  }
  int ci = 0;
  for (const Level& l : merged) {
    char value[32];
    std::snprintf(value, sizeof value, " %.3g", l.K);
    plot.levels.push_back({l.methods + " " + l.tag + value, l.K, colour(ci++),
                           l.methods.rfind("DLO", 0) != 0});
  }
  plot.marks.push_back({"d/H = 0.5 %", 0.005, {0.6, 0.0, 0.0}});
  plot.points.push_back(
      {"peak", own.dh_peak.mean, m_peak.mean, {0.8, 0.1, 0.1}});
  write_plot(plot, dir / "K_vs_dH");

  // Particle maps of the first seed at its snapshots, and the mechanism
  // overlay (DLO slip lines at phi_crit over the DEM rotation map at the
  // snapshot nearest d/H = 2 %).
  std::string overlay_svg;
  json maps = json::array();
  // Per snapshot: the void-ratio and the volumetric-strain map.
  std::vector<std::pair<std::string, std::string>> field_svgs;
  int map_snapshot = -1;
  json rupture;
  double rupture_angle = NAN;
  {
    std::ifstream in(seed_dirs[0] / "snapshots.json");
    const json snaps = in ? json::parse(in) : json();
    std::ifstream mech(dlo_dirs[0] / "mechanism.json");
    const json mechanism = mech ? json::parse(mech) : json();
    const double toe = wall.wall.condition == dem::WallCondition::kB
                           ? 5.0 * particle_size
                           : 0.0;
    int nearest = -1;
    if (snaps.contains("snapshots")) {
      field_svgs.resize(snaps["snapshots"].size());
      for (std::size_t i = 0; i < snaps["snapshots"].size(); ++i) {
        const json& sn = snaps["snapshots"][i];
        const double dh = sn["d_over_H"].get<double>();
        char stem[64];
        std::snprintf(stem, sizeof stem, "map_dH_%g", dh);
        ParticleMapOptions mo;
        mo.particle_size = particle_size;
        mo.force_chains = true;
        mo.title =
            "rotation (colour), displacement (arrows), normal forces "
            "(lines); d/H = " +
            format_number(dh);
        write_particle_map(sn, mo, dir / stem);
        maps.push_back(std::string(stem) + ".png");
        ParticleMapOptions mc;
        mc.particle_size = particle_size;
        mc.colour = ParticleColour::kContactNumber;
        mc.arrows = false;
        mc.title = "contact number (white 0, dark green 6 or more); d/H = " +
                   format_number(dh);
        std::snprintf(stem, sizeof stem, "contacts_dH_%g", dh);
        write_particle_map(sn, mc, dir / stem);
        maps.push_back(std::string(stem) + ".png");
        FieldMapOptions fo;
        fo.particle_size = particle_size;
        fo.time_step = c.get_double("dem.dt");
        std::snprintf(stem, sizeof stem, "void_ratio_dH_%g", dh);
        field_svgs[i].first = write_void_ratio_map(sn, fo, dir / stem);
        maps.push_back(std::string(stem) + ".png");
        std::snprintf(stem, sizeof stem, "strain_dH_%g", dh);
        field_svgs[i].second = write_volumetric_strain_map(sn, fo, dir / stem);
        maps.push_back(std::string(stem) + ".png");
        if (nearest < 0 ||
            std::abs(dh - 0.02) <
                std::abs(snaps["snapshots"][nearest]["d_over_H"].get<double>() -
                         0.02))
          nearest = static_cast<int>(i);
      }
    }
    map_snapshot = nearest;
    if (nearest >= 0) {
      const json& sn = snaps["snapshots"][nearest];
      ParticleMapOptions mo;
      mo.particle_size = particle_size;
      mo.arrows = false;
      mo.mechanism = mechanism;
      mo.rankine_angle_deg =
          passive ? 45.0 - 0.5 * phi_crit : 45.0 + 0.5 * phi_crit;
      mo.toe_y = toe;
      if (passive) {
        rupture_angle = measured_rupture_angle_deg(
            sn, sn["d_over_H"].get<double>() * H0, toe, particle_size);
        if (std::isfinite(rupture_angle)) mo.measured_angle_deg = rupture_angle;
      }
      rupture = {{"d_over_H", sn["d_over_H"]},
                 {"measured_angle_deg",
                  std::isfinite(rupture_angle) ? json(rupture_angle) : json()},
                 {"rankine_angle_deg", mo.rankine_angle_deg}};
      mo.title = "DEM rotation at d/H = " +
                 format_number(sn["d_over_H"].get<double>()) +
                 "; DLO slip lines (green, phi_crit); Rankine line (orange "
                 "dashed); measured rupture line (purple)";
      overlay_svg = write_particle_map(sn, mo, dir / "mechanism_overlay");
      maps.push_back("mechanism_overlay.png");
    }
  }

  json summary = {
      {"scene", "compare"},
      {"mode", passive ? "passive" : "active"},
      {"condition", dem::wall_condition_name(wall.wall.condition)},
      {"strength", strength},
      {"dem", dem_summary},
      {"blocks", blocks},
      {"comparison", rows},
      {"design_check", design},
      {"dlo_failures", dlo_failures},
      {"friction_series", friction_series_json(friction_points)},
      {"figures",
       {"K_vs_dH.png", "K_vs_dH.pdf", "K_vs_dH.svg", "K_vs_tan_delta.png",
        "K_vs_tan_delta.pdf", "K_vs_tan_delta.svg", "delta_vs_delta_w.png",
        "delta_vs_delta_w.pdf", "delta_vs_delta_w.svg"}},
      {"maps", maps},
      {"rupture_surface", rupture},
      {"rampart_version", kVersion},
      {"case", c.to_json()}};
  write_file_atomic(dir / "comparison.csv", csv);
  write_file_atomic(dir / "friction_series.csv",
                    friction_series_csv(friction_points));
  std::string mechanism = overlay_svg;
  if (mechanism.empty()) {
    std::ifstream in(dlo_dirs[0] / "mechanism.svg");  // empty if it failed
    mechanism.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string resolved;
  {
    std::ifstream in(dir / "case.resolved.toml");
    resolved.assign(std::istreambuf_iterator<char>(in), {});
  }
  ReportFigures figures;
  figures.k_vs_dh = plot_svg(plot);
  figures.k_vs_tan_delta = plot_svg(k_tan_plot);
  figures.delta_vs_delta_w = plot_svg(delta_plot);
  figures.mechanism = mechanism;
  if (map_snapshot >= 0) {
    figures.maps.push_back(
        {"Local void ratio on a grid of cells (exact particle-cell areas).",
         field_svgs[map_snapshot].first});
    figures.maps.push_back(
        {"Local volumetric strain per time step from the Delaunay "
         "triangulation of the particle centroids and their velocities "
         "(red dilation, blue contraction).",
         field_svgs[map_snapshot].second});
  }
  write_file_atomic(dir / "report.html",
                    report_html(summary, figures, resolved));
  write_json_atomic(dir / "summary.json", summary);
  return summary;
}

}  // namespace rampart::compare
