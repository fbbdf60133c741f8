#include "rampart/compare/compare_job.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "rampart/compare/characteristics.hpp"
#include "rampart/compare/dem_biaxial_job.hpp"
#include "rampart/compare/dem_wall_job.hpp"
#include "rampart/compare/design_check.hpp"
#include "rampart/compare/dlo_blocks_job.hpp"
#include "rampart/compare/dlo_job.hpp"
#include "rampart/compare/earth_pressure.hpp"
#include "rampart/compare/output.hpp"
#include "rampart/compare/particle_map.hpp"
#include "rampart/compare/plot.hpp"
#include "rampart/compare/report.hpp"
#include "rampart/compare/statistics.hpp"
#include "rampart/compare/strength_source.hpp"
#include "rampart/compare/worker_pool.hpp"
#include "rampart/dlo/dlo.hpp"
#include "rampart/version.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

json read_json_file(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw OutputError(p.string() + ": missing after its run finished");
  return json::parse(in);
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

json interval_json(const MeanInterval& m) {
  auto v = [](double x) { return std::isfinite(x) ? json(x) : json(); };
  return {{"mean", v(m.mean)},
          {"ci95_low", v(m.low())},
          {"ci95_high", v(m.high())},
          {"sd", v(m.sd)},
          {"n", m.n}};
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
  if (from_biaxial)
    tasks.push_back([&] { (void)cached_biaxial_summary(c, cache); });
  const std::int64_t seed0 = c.get_int("scene.seed");
  std::vector<fs::path> seed_dirs;
  for (int i = 0; i < seeds; ++i) {
    const std::int64_t seed = seed0 + i;
    seed_dirs.push_back(dir / "dem" / ("seed_" + std::to_string(seed)));
    tasks.push_back([&c, seed, d = seed_dirs.back()] {
      Case w = c;
      w.set("scene.kind", std::string("wall"));
      w.set("scene.seed", seed);
      (void)run_dem_wall_job(w, d);
    });
  }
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
    }
  const auto outcomes = run_in_processes(tasks, options.jobs);
  const std::size_t first_seed = from_biaxial ? 1 : 0;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    if (outcomes[k].exit_code == 0) continue;
    if (from_biaxial && k == 0) throw_outcome("biaxial test", outcomes[k]);
    if (k < first_seed + seed_dirs.size())
      throw_outcome(
          "DEM wall, " + seed_dirs[k - first_seed].filename().string(),
          outcomes[k]);
    throw_outcome(
        "block analysis, " +
            block_dirs[k - first_seed - seed_dirs.size()].filename().string(),
        outcomes[k]);
  }

  json strength;
  double phi_peak = c.get_double("compare.phi"), phi_crit = phi_peak;
  if (from_biaxial) {
    bool reused = false;
    const json b = cached_biaxial_summary(c, cache, &reused);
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
        {"reused", reused}};
  } else {
    strength = {{"source", "value"},
                {"phi_peak_deg", phi_peak},
                {"phi_crit_deg", phi_crit}};
  }

  // DEM statistics over the seeds.
  std::vector<double> k_peak, k_crit, k_half, delta_mob, h0, width, dh_peak;
  std::vector<std::map<std::string, std::vector<double>>> series;
  double particle_size = 0, dem_seconds = 0;
  int particles = 0;
  for (const fs::path& d : seed_dirs) {
    const json s = read_json_file(d / "summary.json");
    k_peak.push_back(s.at("K_peak").get<double>());
    k_crit.push_back(s.at("K_critical").get<double>());
    if (s.at("K_at_0.5pct").is_number())
      k_half.push_back(s.at("K_at_0.5pct").get<double>());
    delta_mob.push_back(s.at("delta_mobilised_critical").get<double>());
    h0.push_back(s.at("H0").get<double>());
    width.push_back(s.at("W").get<double>());
    dh_peak.push_back(s.at("d_over_H_at_peak").get<double>());
    particle_size = s.at("particle_size").get<double>();
    particles += s.at("particles").get<int>();
    dem_seconds += s.at("seconds").get<double>();
    series.push_back(read_columns(d / "series.csv", {"d_over_H", "K_mean"}));
  }
  const MeanInterval m_peak = mean_interval(k_peak),
                     m_crit = mean_interval(k_crit),
                     m_half = mean_interval(k_half),
                     m_delta = mean_interval(delta_mob);
  const double H0 = mean_interval(h0).mean, W = mean_interval(width).mean;
  json dem_summary = {
      {"seeds", seeds},
      {"K_peak", interval_json(m_peak)},
      {"K_critical", interval_json(m_crit)},
      {"K_at_0.5pct", interval_json(m_half)},
      {"delta_mobilised_critical", interval_json(m_delta)},
      {"d_over_H_at_peak", interval_json(mean_interval(dh_peak))},
      {"H0", H0},
      {"W", W},
      {"particle_size", particle_size},
      {"particles_per_seed", particles / std::max(1, seeds)},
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
  const double dlo_H = std::max(quarter, std::round(H0 / quarter) * quarter);
  const double dlo_W = std::max(quarter, std::round(W / quarter) * quarter);
  dem_summary["dlo_height"] = dlo_H;
  dem_summary["dlo_width"] = dlo_W;
  auto dlo_case = [&](double phi, double delta) {
    Case d = c;
    d.set("scene.kind", std::string("dlo-wall"));
    d.set("dlo.phi", phi);
    d.set("dlo.delta", std::min(delta, phi));
    d.set("dlo.base_phi", deg(std::atan(c.get_double("particles.friction"))));
    d.set("dlo.height", dlo_H);
    d.set("dlo.width", dlo_W);
    if (wall.wall.condition == dem::WallCondition::kB)
      d.set("dlo.raise", 5.0 * particle_size);
    return d;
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
  // A DLO that fails (e.g. numerically, at a very high phi) is recorded
  // in its row and the comparison goes on with the other models; invalid
  // input still stops it.
  const auto dlo_outcomes = run_in_processes(dlo_tasks, options.jobs);
  json dlo_failures = json::array();
  for (std::size_t k = 0; k < dlo_outcomes.size(); ++k) {
    if (dlo_outcomes[k].exit_code == 2)
      throw_outcome("DLO " + dlo_dirs[k].filename().string(), dlo_outcomes[k]);
    if (dlo_outcomes[k].exit_code != 0)
      dlo_failures.push_back({{"run", dlo_dirs[k].filename().string()},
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
            ? read_json_file(dlo_dirs[k] / "summary.json").at("K").get<double>()
            : NAN;
    const EarthPressure r = rankine(q.phi), co = coulomb(q.phi, q.delta),
                        po = powrie(q.phi, q.delta);
    const CharacteristicsResult so = sokolovskii(q.phi, q.delta, passive);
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

  json blocks;
  if (in_situ) {
    std::vector<double> kb;
    for (const fs::path& d : block_dirs)
      kb.push_back(read_json_file(d / "summary.json").at("K").get<double>());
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
          design_passive_coefficients(phi_peak, phi_crit, k, dlo_K);
      json combos = json::array();
      for (const DesignKp& d : rows_k)
        combos.push_back({{"combination", d.combination},
                          {"phi_d", d.phi_d},
                          {"delta_d", d.delta_d},
                          {"gamma_G", d.gamma_G},
                          {"rankine", d.rankine},
                          {"coulomb", d.coulomb},
                          {"powrie", d.powrie},
                          {"sokolovskii", d.sokolovskii},
                          {"dlo", d.dlo}});
      const int g = governing_combination(rows_k, "sokolovskii");
      const DesignKp& gov = rows_k[g];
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
  for (std::size_t i = 0; i < series.size(); ++i) {
    PlotSeries s;
    s.label = i == 0 ? "DEM (each seed)" : "";
    s.x = series[i]["d_over_H"];
    s.y = series[i]["K_mean"];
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
      {"peak", mean_interval(dh_peak).mean, m_peak.mean, {0.8, 0.1, 0.1}});
  write_plot(plot, dir / "K_vs_dH");

  // Particle maps of the first seed at its snapshots, and the mechanism
  // overlay (DLO slip lines at phi_crit over the DEM rotation map at the
  // snapshot nearest d/H = 2 %).
  std::string overlay_svg;
  json maps = json::array();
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
        if (nearest < 0 ||
            std::abs(dh - 0.02) <
                std::abs(snaps["snapshots"][nearest]["d_over_H"].get<double>() -
                         0.02))
          nearest = static_cast<int>(i);
      }
    }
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

  json summary = {{"scene", "compare"},
                  {"mode", passive ? "passive" : "active"},
                  {"condition", dem::wall_condition_name(wall.wall.condition)},
                  {"strength", strength},
                  {"dem", dem_summary},
                  {"blocks", blocks},
                  {"comparison", rows},
                  {"design_check", design},
                  {"dlo_failures", dlo_failures},
                  {"figures", {"K_vs_dH.png", "K_vs_dH.pdf", "K_vs_dH.svg"}},
                  {"maps", maps},
                  {"rupture_surface", rupture},
                  {"rampart_version", kVersion},
                  {"case", c.to_json()}};
  write_file_atomic(dir / "comparison.csv", csv);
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
  write_file_atomic(dir / "report.html",
                    report_html(summary, plot_svg(plot), mechanism, resolved));
  write_json_atomic(dir / "summary.json", summary);
  return summary;
}

}  // namespace rampart::compare
