#include "ramps.hpp"

#include <cmath>
#include <sstream>

namespace rampart::dem {
namespace {

// Shared loop: value_k = from + (to - from) k / changes, applied by `set`.
template <typename Set>
RunStatus ramp(World* world, const char* what, double from, double to,
               const RampOptions& o, Set set) {
  if (o.changes < 1 || o.steps_between < 0 || !std::isfinite(from) ||
      !std::isfinite(to) || to < 0.0) {
    std::ostringstream out;
    out << what << " ramp: changes = " << o.changes
        << " must be >= 1, steps_between = " << o.steps_between
        << " >= 0, target = " << to << " finite and >= 0";
    return {Termination::kInvalidInput, out.str(), 0};
  }
  world->wake_all();
  RunStatus total;
  for (int k = 1; k <= o.changes; ++k) {
    set(from + (to - from) * k / o.changes);
    RunStatus s = world->run(o.steps_between);
    total.steps += s.steps;
    if (s.failed()) {
      s.steps = total.steps;
      return s;
    }
  }
  return total;
}

}  // namespace

RunStatus ramp_friction(World* world, double from, double to,
                        const RampOptions& options) {
  return ramp(world, "friction", from, to, options,
              [world](double f) { world->set_particle_friction(f); });
}

RunStatus ramp_gravity(World* world, double to, const RampOptions& options) {
  return ramp(world, "gravity", world->gravity(), to, options,
              [world](double g) { world->set_gravity(g); });
}

}  // namespace rampart::dem
