// The coupled pipeline (`rampart compare`, scene.kind = "compare"): one
// wall case in, one report out.
//
// Stages (run_compare_job):
//   strength -> phi_peak and phi_crit of the same particles from the
//               biaxial test (cached by content, strength_source.hpp), or
//               compare.phi when compare.phi_source = "value"
//   dem      -> the DEM wall for compare.seeds independent backfills
//               (scene.seed, scene.seed + 1, ...), in parallel worker
//               processes together with the biaxial test; every DEM figure
//               as mean and 95 % confidence interval over the seeds
//   dlo      -> the continuum DLO of the DEM's geometry (its mean retained
//               height H0 and width W, condition and mode, base friction =
//               the particles' friction; H0 and W rounded to a quarter
//               particle size) for phi = phi_crit and phi_peak,
//               each with delta = the DEM's mobilised wall friction and
//               with delta = atan(wall.friction)
//   theory   -> Rankine, Coulomb, Powrie and Sokolovskii for the same
//               phi and delta
//   blocks   -> for an in-situ Voronoi backfill, the rigid-block analysis
//               of each seed's packing (run beside the DEM)
//   design   -> EC7 DA1 C1/C2 design K_p (passive only) for k = 2/3 and 1
//   outputs  -> summary.json, comparison.csv, K_vs_dH.{png,pdf,svg},
//               particle maps of the first seed's snapshots and the
//               mechanism overlay (map_dH_*, mechanism_overlay), report.html
// A delta above the phi it is paired with is capped at phi (recorded).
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
