// The `pack` scene: a tessellation packing and its description.
//
// Stages: options from the case -> seeds -> IMC (optional) -> Voronoi ->
// chamfer -> skin -> descriptors -> write packing.json, packing.svg,
// imc.csv, case.resolved.toml, summary.json. Every check runs before the
// first file is written, so invalid input leaves no partial output.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/packing/geometry.hpp"
#include "rampart/packing/imc.hpp"
#include "rampart/packing/packing.hpp"
#include "rampart/packing/seeds.hpp"

namespace rampart::compare {

struct PackResult {
  packing::Packing packing;
  nlohmann::json summary;
  std::string imc_csv;  // empty without IMC
};

// The seed options of a case, checked: InputError naming the case key.
packing::SeedOptions pack_seed_options(const Case& c);
// The IMC options of a case (target "area" or "circularity"); they are
// checked against the tiling by check_imc_options, once the seeds are
// known.
packing::ImcOptions pack_imc_options(const Case& c);
// InputError naming the case key when `options` cannot target `seeds`
// cells in `domain`.
void check_imc_options(const packing::ImcOptions& options,
                       const packing::Rect& domain, int seeds);

// Every check make_pack makes before it tessellates (seed options, a seed
// in the domain, the IMC options), and the cells it will make. Settings
// only a tessellation can refuse (a skin that collapses a cell, a chamfer
// or min_edge no cell survives) are found by the run.
ScenePlan plan_pack_job(const Case& c);

// Builds the packing a case describes. Throws InputError (naming the case
// key) for settings that no packing can satisfy, e.g. a skin that would
// collapse a cell or an area target the tiling cannot reach.
PackResult make_pack(const Case& c);

// make_pack, then writes every output into `out_dir`; returns the summary.
nlohmann::json run_pack_job(const Case& c,
                            const std::filesystem::path& out_dir);

}  // namespace rampart::compare
