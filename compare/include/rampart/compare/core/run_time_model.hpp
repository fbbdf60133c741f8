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
// compacted scenes of this machine at Box2D's 8 velocity and 3 position
// iterations; a settled stage's cost scales with 1 + the iterations (the
// solver's passes over every contact), the fall's hardly at all (its
// contacts are few). Another machine scales all of them by one factor,
// which the run's own stages (summary.json "stages") give. The set-up
// stages step as dem.setup_* says, the test as dem.dt and its iterations.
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
                            double particles, int velocity_iterations = 8,
                            int position_iterations = 3);

// The settled cost per particle-step (µs) of a scene's set-up stages (the
// ramps, the confinement) and of its test (the wall's motion, the
// shearing), each at its own iterations (dem.setup_* and dem.*).
struct SettledCosts {
  double setup = 0;
  double test = 0;
};
SettledCosts settled_costs(std::string_view shape, double particles,
                           const dem::SceneDem& dem);

// The steps of a deposition of `particles` of size d into a container
// `width` wide under `gravity` at time step dt: the free fall from the top
// of the drop column, and the measured settling after it under the rest
// rule `rest`.
double deposition_steps(double particles, double d, double width,
                        double gravity, double dt, dem::DepositionRest rest);

}  // namespace rampart::compare
