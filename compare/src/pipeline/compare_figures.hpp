// The figures and the report of a comparison: K against d/H with the
// models' levels, the K - tan(delta) figures of the friction series, the
// particle and field maps of the first seed's snapshots with the mechanism
// overlay, and report.html. Private to compare/.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/dem_seeds.hpp"
#include "pipeline/friction_series.hpp"
#include "rampart/compare/figures/biaxial_curves.hpp"
#include "rampart/compare/figures/plot.hpp"

namespace rampart::compare {

// The strength a model's K on the K - d/H figure is at.
enum class LevelStrength {
  kPhiCrit,
  kPhiPeak,
  kRigidBlocks,  // the blocks: interface friction, rigid and associative
};

// One model's K, drawn as a level of the K - d/H figure.
struct ModelLevel {
  std::string method;  // a comparison row's method: "dlo", "rankine", ...
  LevelStrength strength = LevelStrength::kPhiCrit;
  double K = 0;
};

// K against d/H: each seed's curve, with two seeds or more their mean
// (each seed interpolated linearly onto the first seed's d/H rows, over the
// range every seed covers) and around it the 95 % interval of the mean
// from three seeds on, else the seeds' range, as a band; one level per
// model (models of the same strength that agree to 0.5 % share one, as a
// smooth wall makes every theory Rankine), the d/H = 0.5 % mark and the
// mean peak.
Plot k_vs_dh_plot(const std::string& title, const std::vector<DemCurve>& seeds,
                  const std::vector<ModelLevel>& levels, double dh_peak,
                  double k_peak);

// The friction series' figures, written as DIR/K_vs_tan_delta.* and
// DIR/delta_vs_delta_w.*.
struct FrictionFigures {
  Plot k_vs_tan_delta, delta_vs_wall_friction;
};
FrictionFigures write_friction_figures(
    const std::vector<FrictionSeriesPoint>& points, double phi_crit_deg,
    double particle_friction, bool passive, const std::filesystem::path& dir);

// What the maps are drawn from.
struct SnapshotMapInputs {
  std::filesystem::path snapshots;  // the first seed's snapshots.json
  std::filesystem::path mechanism;  // the DLO's mechanism.json at phi_crit
  double particle_size = 0;         // m
  double H0 = 0;                    // m, the retained height
  double toe = 0;                   // m, the wall's toe above the base
  double time_step = 0;             // s, dem.dt
  double phi_crit_deg = 0;
  double dlo_K = 0;  // the DLO's K at phi_crit, whose mechanism is drawn
  bool passive = true;
};

struct SnapshotMaps {
  nlohmann::json files = nlohmann::json::array();  // summary.json "maps"
  // False without snapshots: no overlay, no rupture, no field maps below.
  bool overlay = false;
  nlohmann::json rupture;  // summary.json "rupture_surface"; null: none
  std::string overlay_svg;
  // The void-ratio and volumetric-strain maps at the overlay's snapshot.
  std::string void_ratio_svg, strain_svg;
};

// Per snapshot (map_dH_*, contacts_dH_*, void_ratio_dH_*, strain_dH_*),
// then the mechanism overlay at the snapshot nearest d/H = 2 %: the DLO
// slip lines at phi_crit over the DEM rotation map, with the Rankine line
// and (passive) the measured rupture line. Writes into DIR.
SnapshotMaps write_snapshot_maps(const SnapshotMapInputs& in,
                                 const std::filesystem::path& dir);

// DIR/report.html: the summary with the figures, the overlay (or, without
// one, the DLO's own mechanism figure `dlo_mechanism_svg`), the field maps
// and DIR/case.resolved.toml under inputs.
// With `biaxial`, the biaxial test's curves under the strength.
void write_compare_report(const nlohmann::json& summary, const Plot& k_vs_dh,
                          const FrictionFigures& friction,
                          const SnapshotMaps& maps,
                          const std::filesystem::path& dlo_mechanism_svg,
                          const std::optional<BiaxialCurvePlots>& biaxial,
                          const std::filesystem::path& dir);

}  // namespace rampart::compare
