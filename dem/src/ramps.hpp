// Gradual changes to a settled assembly (Li 2020, ch. 5): friction from the
// deposition value to the testing value, gravity to zero, in steps with
// solver steps in between so the sample is not disturbed. The steps are
// RampOptions (scene_options.hpp).
#pragma once

#include "rampart/dem/run_status.hpp"
#include "rampart/dem/scene_options.hpp"
#include "rampart/dem/world.hpp"

namespace rampart::dem {

// Sets the particle friction to from + (to - from) k / changes for
// k = 1..changes, running steps_between steps after each. Wakes all bodies
// first (a sleeping island would ignore the change).
RunStatus ramp_friction(World* world, double from, double to,
                        const RampOptions& options = {});

// The same for gravity, from the world's current value to `to` (m/s2).
RunStatus ramp_gravity(World* world, double to,
                       const RampOptions& options = {});

}  // namespace rampart::dem
