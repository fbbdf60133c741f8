// The coupled pipeline (`rampart compare`, scene.kind = "compare"): one
// wall case in, one report out. The biaxial test of the particles (or
// compare.phi) gives phi_peak and phi_crit; the DEM wall runs for
// compare.seeds independent backfills; the DLO, Rankine, Coulomb, Powrie
// and Sokolovskii are evaluated at the same phi and delta (the DEM's
// mobilised one and atan(wall.friction), capped at phi), with the EC7
// design check of a passive wall. Outputs in DIR: summary.json,
// comparison.csv, friction_series.csv, the figures (K_vs_dH,
// K_vs_tan_delta, delta_vs_delta_w), the particle maps and the mechanism
// overlay, report.html; the runs it made under DIR/dem, DIR/dlo,
// DIR/friction_series and DIR/blocks. The stages are listed in
// compare_job.cpp.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

struct CompareRunOptions {
  int jobs = 0;  // worker processes; 0: the number of cores
  // Where biaxial runs are cached; empty: DIR/cache.
  std::filesystem::path cache;
};

nlohmann::json run_compare_job(const Case& c, const std::filesystem::path& dir,
                               const CompareRunOptions& options = {});

}  // namespace rampart::compare
