// The DEM walls of a comparison: which wall configurations run, where
// each seed's run goes, and the figures of a configuration over its
// seeds. Private to compare/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/statistics.hpp"

namespace rampart::compare {

// One DEM wall configuration of the comparison: the case's own (condition,
// wall friction) or a point of the K - tan(delta) series.
struct WallConfig {
  std::string condition;  // "A" | "B"
  double wall_friction = 0;
  std::vector<std::filesystem::path> seed_dirs;  // one run per seed
};

// The case's own configuration first (in DIR/dem; every figure but the
// friction series comes from it), then the other wall frictions of
// compare.wall_frictions and, with compare.conditions = "both", the other
// condition (in DIR/friction_series/<condition>_tanw_<friction>).
std::vector<WallConfig> wall_configurations(const Case& c,
                                            const std::filesystem::path& dir,
                                            int seeds);

// The case with the configuration's condition and wall friction.
Case configuration_case(const Case& c, const WallConfig& w);

// One seed's K against d/H (its series.csv).
struct DemCurve {
  std::vector<double> d_over_h, k;
};

// The DEM figures of one configuration over its seeds.
struct DemStats {
  MeanInterval k_peak, k_crit, k_half, delta_mob, dh_peak;
  MeanInterval tan_delta_peak, tan_delta_crit;
  double H0 = 0, W = 0, particle_size = 0, seconds = 0;
  int particles = 0;                     // summed over the seeds
  std::vector<DemCurve> curves;          // one per seed
  std::vector<double> inertial_numbers;  // the wall's I, one per seed
};

// Why a DEM K at d/H = 0.5 % is missing (DemStats::k_half has n = 0): no
// seed got there.
inline const std::string kNoHalfPercent =
    "no DEM seed reached d/H = 0.5 % (wall.travel_dH too short)";

// Reads each seed's summary.json and series.csv; throws OutputError when
// a summary is missing.
DemStats read_dem_stats(const std::vector<std::filesystem::path>& seed_dirs);

}  // namespace rampart::compare
