// validate() of the option structs: each names the field and the rule.
#include <cmath>
#include <sstream>

#include "deposition.hpp"
#include "rampart/dem/body.hpp"
#include "rampart/dem/world_options.hpp"

namespace rampart::dem {
namespace {

bool fail(std::string* why, const char* field, double value, const char* rule) {
  if (why) {
    std::ostringstream out;
    out << field << " = " << value << ": " << rule;
    *why = out.str();
  }
  return false;
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

bool BlowUpGuardOptions::validate(std::string* why) const {
  if (!positive(max_travel_per_step))
    return fail(why, "guard.max_travel_per_step", max_travel_per_step,
                "must be > 0");
  if (!(std::isfinite(energy_factor) && energy_factor > 1.0))
    return fail(why, "guard.energy_factor", energy_factor, "must be > 1");
  if (!positive(reference_speed))
    return fail(why, "guard.reference_speed", reference_speed, "must be > 0");
  return true;
}

bool WorldOptions::validate(std::string* why) const {
  if (!positive(dt)) return fail(why, "dt", dt, "must be > 0");
  if (velocity_iterations < 1)
    return fail(why, "velocity_iterations", velocity_iterations,
                "must be >= 1");
  if (position_iterations < 1)
    return fail(why, "position_iterations", position_iterations,
                "must be >= 1");
  if (!non_negative(gravity))
    return fail(why, "gravity", gravity, "must be >= 0 (it acts downwards)");
  if (!(non_negative(skin) && skin <= 0.05))
    return fail(why, "skin", skin, "must be in [0, 0.05]");
  return guard.validate(why);
}

bool BoxDef::validate(std::string* why) const {
  if (kind == BodyKind::kParticle)
    return fail(why, "box.kind", 0, "must be static, kinematic or dynamic");
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) ||
      !std::isfinite(angle))
    return fail(why, "box.centre", centre.x, "pose must be finite");
  if (!(std::isfinite(half_width) && half_width > 0.005))
    return fail(why, "box.half_width", half_width, "must be > 0.005 m");
  if (!(std::isfinite(half_height) && half_height > 0.005))
    return fail(why, "box.half_height", half_height, "must be > 0.005 m");
  if (!non_negative(friction))
    return fail(why, "box.friction", friction, "must be >= 0");
  if (kind == BodyKind::kDynamic && !positive(density))
    return fail(why, "box.density", density, "must be > 0");
  if (!std::isfinite(gravity_scale))
    return fail(why, "box.gravity_scale", gravity_scale, "must be finite");
  return true;
}

bool DepositionOptions::validate(std::string* why) const {
  if (!positive(container.width))
    return fail(why, "container.width", container.width, "must be > 0");
  if (!non_negative(container.base_friction))
    return fail(why, "container.base_friction", container.base_friction,
                "must be >= 0");
  if (!non_negative(container.wall_friction))
    return fail(why, "container.wall_friction", container.wall_friction,
                "must be >= 0");
  if (!positive(container.wall_thickness))
    return fail(why, "container.wall_thickness", container.wall_thickness,
                "must be > 0");
  if (!positive(density)) return fail(why, "density", density, "must be > 0");
  if (!non_negative(friction))
    return fail(why, "friction", friction, "must be >= 0");
  if (!non_negative(drop_clearance))
    return fail(why, "drop_clearance", drop_clearance, "must be >= 0");
  if (!(std::isfinite(drop_fill) && drop_fill > 0.0 && drop_fill <= 0.5))
    return fail(why, "drop_fill", drop_fill,
                "must be in (0, 0.5] (random discs jam near 0.55)");
  if (!positive(settle_speed))
    return fail(why, "settle_speed", settle_speed, "must be > 0");
  if (quiet_steps < 1)
    return fail(why, "quiet_steps", quiet_steps, "must be >= 1");
  if (max_steps < 1)
    return fail(why, "max_steps", static_cast<double>(max_steps),
                "must be >= 1");
  return true;
}

}  // namespace rampart::dem
