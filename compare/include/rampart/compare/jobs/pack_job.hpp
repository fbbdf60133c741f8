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
#include "rampart/packing/packing.hpp"

namespace rampart::compare {

struct PackResult {
  packing::Packing packing;
  nlohmann::json summary;
  std::string imc_csv;  // empty without IMC
};

// Builds the packing a case describes. Throws InputError (naming the case
// key) for settings that no packing can satisfy, e.g. a skin that would
// collapse a cell or an area target the tiling cannot reach.
PackResult make_pack(const Case& c);

// make_pack, then writes every output into `out_dir`; returns the summary.
nlohmann::json run_pack_job(const Case& c,
                            const std::filesystem::path& out_dir);

}  // namespace rampart::compare
