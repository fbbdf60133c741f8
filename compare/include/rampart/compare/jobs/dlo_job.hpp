// The `dlo-wall` and `dlo-footing` scenes: problem from the case,
// DLO solve, summary.json, mechanism.json, mechanism.svg, case.resolved.toml.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dlo/dlo.hpp"
#include "rampart/dlo/scenes.hpp"

namespace rampart::compare {

// Wall geometry, soil and solver settings of a case (dlo.* and wall.*);
// throws InputError naming the key for a value no wall can have.
dlo::WallOptions dlo_wall_options(const Case& c);
dlo::DloOptions dlo_solver_options(const Case& c);

// The continuum DLO (scene.kind "dlo-wall") of a wall case: the case's
// wall, particles and dlo fields, with dlo.phi = phi, dlo.delta =
// min(delta, phi) and the base's friction that of the particles (the
// DEM's base carries the particles' friction). Validated.
Case dlo_wall_case_for(const Case& c, double phi_deg, double delta_deg);

// K = 2 P / (gamma H^2) with P the horizontal force on the wall (passive:
// the force pushing the soil; active: the thrust holding it) and H the
// retained height next to the wall.
double earth_pressure_coefficient(const dlo::WallOptions& wall,
                                  double wall_force);

// Every check the run makes before it builds the LP (the options, the
// node lattice) and its size: nodes, node pairs, the least memory.
// Throws the run's InputError.
ScenePlan plan_dlo_wall_job(const Case& c);

// Solves and writes every output; throws SolveError (exit 3) when the LP
// has no optimum (infeasible, unbounded, numerical failure).
nlohmann::json run_dlo_wall_job(const Case& c,
                                const std::filesystem::path& dir);

// The strip footing of a case (footing.*; scene.kind "dlo-footing").
dlo::FootingOptions dlo_footing_options(const Case& c);

// As plan_dlo_wall_job, for the footing.
ScenePlan plan_dlo_footing_job(const Case& c);

// Strip footing on the surface, solved with the case's dlo.* settings:
// N_c = q_f / c from the collapse load. Writes the outputs of
// run_dlo_wall_job; throws InputError for a footing or solver setting the
// DLO refuses, SolveError (exit 3) for an LP with no optimum.
nlohmann::json run_dlo_footing_job(const Case& c,
                                   const std::filesystem::path& dir);

}  // namespace rampart::compare
