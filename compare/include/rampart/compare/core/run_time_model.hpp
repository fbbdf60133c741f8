// The run-time model of the DEM scenes: a run's time predicted before it
// starts, stage by stage, as steps x particles x a measured cost per
// particle-step (docs/benchmarks.md, "Run-time model", gives the
// measurements the constants come from and how far off the prediction
// was on runs it was not fitted to).
//
//   deposit   the fall from the drop column (10 d above the base up to
//             where the particles' bounding circles fill 40 % of it) takes
//             its free-fall time sqrt(2 h / g); settling takes a measured
//             fraction of it again; none for an in-situ packing;
//   ramp      the ramps' own steps (changes x steps between; the biaxial
//             test ramps friction and then gravity);
//   confine   (biaxial) the platen at its speed cap over a measured
//             fraction of the sample height, plus the hold;
//   motion    the wall's travel, or the shearing: exact.
//
// Each stage's cost per particle-step is the shape's, measured on the
// compacted scenes of this machine. It does not depend on the solver's
// iterations: the full-size wall's motion at 1/30 s cost 2.91 µs per
// particle-step at 4 and 2 iterations and 2.79 at 8 and 3 (paired, the
// same within the noise; Box2D's step is its collision and island
// set-up more than its iterations). Another machine scales all of them
// by one factor, which the run's own stages (summary.json "stages") give.
// The set-up stages take their steps at dem.setup_dt, the test at dem.dt.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dem/scene_options.hpp"

namespace rampart::compare {

struct StageEstimate {
  std::string stage;
  double steps = 0;
  double particles = 0;
  double us_per_particle_step = 0;
  double seconds() const {
    return 1e-6 * steps * particles * us_per_particle_step;
  }
};

struct RunTimeEstimate {
  std::vector<StageEstimate> stages;
  double seconds() const;
  // "about 4.2 min (deposit 1.1, ramp 0.1, motion 3.0 min; 1490 particles)"
  std::string text() const;
};

// Prints "rampart: <scene> run time predicted <text>" to stderr from the
// plan's "predicted_seconds" cost; nothing when the plan has none.
void print_predicted_time(const ScenePlan& plan, const std::string& scene);

// The measured cost (µs) of one particle-step of `shape` ("disc",
// "dodecagon", "hexagon", "ngon", "voronoi") in a stage of an assembly of
// `particles`: the fall (`falling`) or a settled, compacted assembly.
double us_per_particle_step(std::string_view shape, bool falling,
                            double particles);

// The steps of a deposition of `particles` of size d into a container
// `width` wide under `gravity` at time step dt: the free fall from the top
// of the drop column, and the measured settling after it under the rest
// rule `rest`.
double deposition_steps(double particles, double d, double width,
                        double gravity, double dt, dem::DepositionRest rest);

}  // namespace rampart::compare
