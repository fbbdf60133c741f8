// Private: the ParaView files of the limit analyses (docs/user-guide.md,
// "ParaView files"), written beside mechanism.json when output.vtk is
// anything but false: a mechanism has no time, so a list's values do not
// apply to it.
//   DLO (wall, footing): vtk/mechanism.vtp, one line per discontinuity of
//     the mechanism; vtk/domain.vtp, the soil domain and its boundary
//     edges.
//   Rigid blocks: vtk/blocks.vtp, one polygon per block with its motion;
//     vtk/interfaces.vtp, one line per interface with its forces.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/core/vtk.hpp"
#include "rampart/dlo/blocks.hpp"
#include "rampart/dlo/dlo.hpp"

namespace rampart::compare {

vtk::PolyData dlo_mechanism_polydata(const dlo::Problem& problem,
                                     const dlo::DloResult& result);
vtk::PolyData dlo_domain_polydata(const dlo::Problem& problem);
vtk::PolyData blocks_polydata(const dlo::BlockProblem& problem,
                              const dlo::BlockResult& result);
vtk::PolyData interfaces_polydata(const dlo::BlockProblem& problem,
                                  const dlo::BlockResult& result);

// Write a run's two files into DIR/vtk/ and return summary.json's "vtk":
// {"files": [paths relative to DIR]}.
nlohmann::json write_dlo_vtk(const std::filesystem::path& dir,
                             const dlo::Problem& problem,
                             const dlo::DloResult& result);
nlohmann::json write_blocks_vtk(const std::filesystem::path& dir,
                                const dlo::BlockProblem& problem,
                                const dlo::BlockResult& result);

}  // namespace rampart::compare
