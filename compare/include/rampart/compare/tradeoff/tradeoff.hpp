// The speed-accuracy measurement (`rampart bench tradeoff`): around one
// case, every numerical knob of each model one at a time, plus a small
// grid of the pairs that matter most, each setting timed and its K set
// against the knob's most expensive setting that ran.
//
// Models and knobs (values ordered cheapest first; the case's own value
// is always among them):
//   dem  (the case's wall, scene.seed + 0 .. seeds-1 for every setting)
//        dem.dt 1/15 .. 1/480 s; velocity iterations 2 .. 32; position
//        iterations 1 .. 12; wall speed as the inertial number I = 4e-3
//        .. 2.5e-4 (v = I H0 sqrt(g H0 / 2) / d); H/d 10, 20, 40;
//        packing.skin 0.05 .. 1e-5 m (in-situ Voronoi backfills only);
//        output.interval 0.005 .. 0.0005 d/H; wall.stop settled / travel;
//        grids dt x velocity iterations and dt x wall speed
//   dlo  (the case's wall geometry at phi_crit, delta = atan(wall
//        friction)) dlo.nodes 250 .. 8000; adaptive vs the full LP at 250,
//        500 and the case's nodes (at most 1000: the full LP holds every
//        node pair); dlo.solver; dlo.tolerance 1e-4 .. 1e-9; the
//        domain's width from the Coulomb wedge's reach or the case's box
//   characteristics  (Sokolovskii at the same phi and delta, and at
//        delta = 2/3 phi) the net from 12 x 6 to 1600 x 800 (surface
//        points x fan lines)
//
// Per setting: seconds per run (wall clock, measured inside the runs of
// one sweep, so settings compare side by side), K_peak and K_critical
// (DEM: mean and 95 % interval over the seeds) or K, the deviation from
// the knob's reference (its most expensive setting that finished; DEM:
// mean and 95 % interval of the per-seed differences), the inertial
// number and whether every seed stayed quasi-static.
//
// Budget: the base runs (the DEM seeds, the biaxial test for phi_crit,
// the DLO) run first and calibrate a cost model (particles x steps x
// iterations for the DEM, nodes^1.5 for the DLO); the other settings are
// then taken cheapest first while their predicted time, spread over the
// workers, fits what is left, and a run that would end past the budget
// (less 15 s kept for the characteristics and the tables) is not
// started. What was left out is in the table with its predicted
// time. Runs live in DIR/runs/<hash>/ like a sweep's, so running again
// with a larger budget only adds what is missing.
//
// Outputs: DIR/tradeoff.csv, DIR/tradeoff.md (the same as Markdown
// tables), DIR/pareto_<model>.{png,pdf,svg} (deviation against seconds,
// log axis, the Pareto front joined), DIR/summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"

namespace rampart::compare {

struct TradeoffOptions {
  double budget_minutes = 30.0;  // the whole measurement, > 0
  int seeds = 0;  // DEM seeds per setting; 0: compare.seeds, at least 2
  int jobs = 0;   // worker processes; 0: the number of cores
  bool quiet = false;
};

// The measurement's checks before its first run (a wall case, the budget,
// the seeds, the DEM wall's and the DLO's options) and its size: the
// budget is its cost. Throws the InputError run_tradeoff would.
ScenePlan plan_tradeoff(const Case& c, const TradeoffOptions& options);

// The wall-clock seconds the run-time model predicts for `runs` (DEM
// walls and biaxial tests) spread over `jobs` workers (0: the cores):
// their total over the workers, or the longest run if that is more.
double base_runs_seconds(const std::vector<Case>& runs, int jobs);

// Runs the measurement for a case of scene.kind "compare" or "wall" (the
// DEM wall, its DLO and characteristics) into `out`; returns summary.json.
// Throws InputError for another scene kind or bad options, SolveError
// when a base run fails (nothing to calibrate against).
nlohmann::json run_tradeoff(const Case& c, const std::filesystem::path& out,
                            const TradeoffOptions& options);

}  // namespace rampart::compare
