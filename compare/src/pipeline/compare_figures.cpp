#include "pipeline/compare_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <utility>

#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/statistics.hpp"
#include "rampart/compare/figures/field_maps.hpp"
#include "rampart/compare/figures/particle_map.hpp"
#include "rampart/compare/figures/report.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string display_name(const std::string& method) {
  if (method == "dlo") return "DLO";
  if (method == "sokolovskii") return "Sokolovskii";
  if (method == "powrie") return "Powrie";
  if (method == "coulomb") return "Coulomb";
  if (method == "blocks") return "Blocks";
  return "Rankine";
}

std::string strength_text(LevelStrength s) {
  switch (s) {
    case LevelStrength::kPhiCrit:
      return "φ_crit";
    case LevelStrength::kPhiPeak:
      return "φ_peak";
    case LevelStrength::kRigidBlocks:
      return "(rigid, associative)";
  }
  return "";
}

Colour colour(int k) {
  static const Colour palette[] = {{0.85, 0.37, 0.01}, {0.11, 0.62, 0.47},
                                   {0.46, 0.44, 0.70}, {0.91, 0.16, 0.54},
                                   {0.40, 0.65, 0.12}, {0.90, 0.67, 0.01},
                                   {0.12, 0.47, 0.71}};
  return palette[k % 7];
}

// Models of one strength whose K agree to 0.5 %, drawn as one level.
struct SharedLevel {
  std::vector<std::string> methods;  // display names, in the levels' order
  LevelStrength strength;
  double K;
};

std::vector<SharedLevel> shared_levels(const std::vector<ModelLevel>& levels) {
  std::vector<SharedLevel> out;
  for (const ModelLevel& m : levels) {
    bool joined = false;
    for (SharedLevel& l : out)
      if (l.strength == m.strength &&
          std::abs(l.K - m.K) <= 0.005 * std::abs(m.K)) {
        l.methods.push_back(display_name(m.method));
        joined = true;
        break;
      }
    if (!joined) out.push_back({{display_name(m.method)}, m.strength, m.K});
  }
  return out;
}

// "DLO, Sokolovskii φ_crit 4.21": the methods, the strength, then K. A
// level led by the DLO is solid, every other dashed.
PlotLevel legend_level(const SharedLevel& l, int index) {
  std::string methods;
  for (const std::string& m : l.methods)
    methods += (methods.empty() ? "" : ", ") + m;
  char value[32];
  std::snprintf(value, sizeof value, " %.3g", l.K);
  return {methods + " " + strength_text(l.strength) + value, l.K, colour(index),
          l.methods.front() != "DLO"};
}

std::string map_stem(const char* prefix, double dh) {
  char stem[64];
  std::snprintf(stem, sizeof stem, "%s_dH_%g", prefix, dh);
  return stem;
}

// The four maps of one snapshot, appended to `out.files`; returns its
// void-ratio and volumetric-strain SVGs.
std::pair<std::string, std::string> write_one_snapshot(
    const json& sn, const SnapshotMapInputs& in, const fs::path& dir,
    SnapshotMaps& out) {
  const double dh = sn["d_over_H"].get<double>();
  ParticleMapOptions mo;
  mo.particle_size = in.particle_size;
  mo.force_chains = true;
  mo.title =
      "rotation (colour), displacement (arrows), normal forces "
      "(lines); d/H = " +
      format_number(dh);
  write_particle_map(sn, mo, dir / map_stem("map", dh));
  out.files.push_back(map_stem("map", dh) + ".png");
  ParticleMapOptions mc;
  mc.particle_size = in.particle_size;
  mc.colour = ParticleColour::kContactNumber;
  mc.arrows = false;
  mc.title = "contact number (white 0, dark green 6 or more); d/H = " +
             format_number(dh);
  write_particle_map(sn, mc, dir / map_stem("contacts", dh));
  out.files.push_back(map_stem("contacts", dh) + ".png");
  FieldMapOptions fo;
  fo.particle_size = in.particle_size;
  fo.time_step = in.time_step;
  std::pair<std::string, std::string> fields;
  fields.first = write_void_ratio_map(sn, fo, dir / map_stem("void_ratio", dh));
  out.files.push_back(map_stem("void_ratio", dh) + ".png");
  fields.second =
      write_volumetric_strain_map(sn, fo, dir / map_stem("strain", dh));
  out.files.push_back(map_stem("strain", dh) + ".png");
  return fields;
}

// The mechanism overlay at snapshot `sn`; fills out.rupture and
// out.overlay_svg.
void write_overlay(const json& sn, const json& mechanism,
                   const SnapshotMapInputs& in, const fs::path& dir,
                   SnapshotMaps& out) {
  ParticleMapOptions mo;
  mo.particle_size = in.particle_size;
  mo.arrows = false;
  mo.mechanism = mechanism;
  mo.rankine_angle_deg =
      in.passive ? 45.0 - 0.5 * in.phi_crit_deg : 45.0 + 0.5 * in.phi_crit_deg;
  mo.toe_y = in.toe;
  double rupture_angle = NAN;
  if (in.passive) {
    rupture_angle = measured_rupture_angle_deg(
        sn, sn["d_over_H"].get<double>() * in.H0, in.toe, in.particle_size);
    if (std::isfinite(rupture_angle)) mo.measured_angle_deg = rupture_angle;
  }
  out.rupture = {{"d_over_H", sn["d_over_H"]},
                 {"rankine_angle_deg", mo.rankine_angle_deg}};
  set_result(out.rupture, "measured_angle_deg", rupture_angle,
             !std::isfinite(rupture_angle),
             in.passive ? "no rupture line found in the rotation map"
                        : "measured for a passive wall only");
  mo.phi_deg = in.phi_crit_deg;
  mo.mechanism_K = in.dlo_K;
  char k_dem[64] = "";
  if (sn.contains("K") && sn["K"].is_number())
    std::snprintf(k_dem, sizeof k_dem, ", K = %.3f", sn["K"].get<double>());
  mo.title = "DEM particle rotation of seed 1 at d/H = " +
             format_number(sn["d_over_H"].get<double>()) + k_dem +
             ", with the DLO mechanism at phi_crit over it";
  out.overlay_svg = write_particle_map(sn, mo, dir / "mechanism_overlay");
  out.files.push_back("mechanism_overlay.png");
}

json read_json_or_null(const fs::path& p) {
  std::ifstream in(p);
  return in ? json::parse(in) : json();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);  // empty when missing
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// K of one seed at d/H = x, linear between its rows; NaN outside them.
double k_at(const DemCurve& c, double x) {
  const auto& d = c.d_over_h;
  if (d.empty() || x < d.front() || x > d.back()) return NAN;
  const auto hi = std::lower_bound(d.begin(), d.end(), x);
  const std::size_t j = static_cast<std::size_t>(hi - d.begin());
  if (j == 0 || *hi == x) return c.k[j];
  const double t = (x - d[j - 1]) / (d[j] - d[j - 1]);
  return c.k[j - 1] + t * (c.k[j] - c.k[j - 1]);
}

// The seeds' mean K against d/H with its band (statistics.hpp: the 95 %
// interval from three seeds, the range below).
PlotSeries seed_mean_series(const std::vector<DemCurve>& seeds) {
  PlotSeries m;
  m.label = "DEM, mean of " + std::to_string(seeds.size()) + " seeds (" +
            (seeds.size() >= kMinValuesForInterval ? "95 % interval"
                                                   : "their range") +
            ")";
  m.colour = {0.1, 0.1, 0.1};
  m.width = 1.8;
  m.band = true;
  double end = HUGE_VAL;
  for (const DemCurve& c : seeds)
    end = std::min(end, c.d_over_h.empty() ? -HUGE_VAL : c.d_over_h.back());
  for (double x : seeds[0].d_over_h) {
    if (x > end) break;
    std::vector<double> k;
    for (const DemCurve& c : seeds) k.push_back(k_at(c, x));
    const MeanInterval mi = positive_mean_interval(k);
    if (!std::isfinite(mi.mean)) continue;
    m.x.push_back(x);
    m.y.push_back(mi.mean);
    m.y_low.push_back(mi.band_low());
    m.y_high.push_back(mi.band_high());
  }
  return m;
}

}  // namespace

Plot k_vs_dh_plot(const std::string& title, const std::vector<DemCurve>& seeds,
                  const std::vector<ModelLevel>& levels, double dh_peak,
                  double k_peak) {
  Plot plot;
  plot.title = title;
  plot.x_label = "wall displacement d/H";
  plot.y_label = "K = 2P / (gamma H^2)";
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    PlotSeries s;
    s.label = i == 0 ? "DEM, each seed" : "";
    s.x = seeds[i].d_over_h;
    s.y = seeds[i].k;
    s.colour = {0.6, 0.6, 0.6};
    s.width = 0.8;
    plot.series.push_back(std::move(s));
  }
  if (seeds.size() >= 2) plot.series.push_back(seed_mean_series(seeds));
  int index = 0;
  for (const SharedLevel& l : shared_levels(levels))
    plot.levels.push_back(legend_level(l, index++));
  plot.marks.push_back({"d/H = 0.5 %", 0.005, {0.6, 0.0, 0.0}});
  plot.points.push_back({"peak", dh_peak, k_peak, {0.8, 0.1, 0.1}});
  return plot;
}

FrictionFigures write_friction_figures(
    const std::vector<FrictionSeriesPoint>& points, double phi_crit_deg,
    double particle_friction, bool passive, const fs::path& dir) {
  FrictionFigures out;
  out.k_vs_tan_delta = k_vs_tan_delta_plot(points, phi_crit_deg, passive);
  out.delta_vs_wall_friction =
      delta_vs_wall_friction_plot(points, phi_crit_deg, particle_friction);
  write_plot(out.k_vs_tan_delta, dir / "K_vs_tan_delta");
  write_plot(out.delta_vs_wall_friction, dir / "delta_vs_delta_w");
  return out;
}

SnapshotMaps write_snapshot_maps(const SnapshotMapInputs& in,
                                 const fs::path& dir) {
  SnapshotMaps out;
  const json snaps = read_json_or_null(in.snapshots);
  const json mechanism = read_json_or_null(in.mechanism);
  if (!snaps.contains("snapshots")) return out;
  const json& list = snaps["snapshots"];
  // Per snapshot: the void-ratio and the volumetric-strain map.
  std::vector<std::pair<std::string, std::string>> fields;
  int nearest = -1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    fields.push_back(write_one_snapshot(list[i], in, dir, out));
    const double dh = list[i]["d_over_H"].get<double>();
    if (nearest < 0 ||
        std::abs(dh - 0.02) <
            std::abs(list[nearest]["d_over_H"].get<double>() - 0.02))
      nearest = static_cast<int>(i);
  }
  if (nearest < 0) return out;
  write_overlay(list[nearest], mechanism, in, dir, out);
  out.overlay = true;
  out.void_ratio_svg = fields[nearest].first;
  out.strain_svg = fields[nearest].second;
  return out;
}

void write_compare_report(const json& summary, const Plot& k_vs_dh,
                          const FrictionFigures& friction,
                          const SnapshotMaps& maps,
                          const fs::path& dlo_mechanism_svg,
                          const std::optional<BiaxialCurvePlots>& biaxial,
                          const fs::path& dir) {
  ReportFigures figures;
  if (biaxial) {
    figures.biaxial_phi = plot_svg(biaxial->phi);
    figures.biaxial_volume = plot_svg(biaxial->volume);
  }
  figures.k_vs_dh = plot_svg(k_vs_dh);
  figures.k_vs_tan_delta = plot_svg(friction.k_vs_tan_delta);
  figures.delta_vs_delta_w = plot_svg(friction.delta_vs_wall_friction);
  figures.mechanism = maps.overlay_svg.empty() ? read_text(dlo_mechanism_svg)
                                               : maps.overlay_svg;
  if (maps.overlay) {
    figures.maps.push_back(
        {"Local void ratio on a grid of cells (exact particle-cell areas).",
         maps.void_ratio_svg});
    figures.maps.push_back(
        {"Local volumetric strain per time step from the Delaunay "
         "triangulation of the particle centroids and their velocities "
         "(red dilation, blue contraction).",
         maps.strain_svg});
  }
  write_file_atomic(
      dir / "report.html",
      report_html(summary, figures, read_text(dir / "case.resolved.toml")));
}

}  // namespace rampart::compare
