// validate() of the option structs: each names the field and the rule
// (a nested struct's fields under its member name, "guard.energy_factor").
#include <cmath>

#include "deposition.hpp"
#include "rampart/dem/body.hpp"
#include "rampart/dem/world_options.hpp"

namespace rampart::dem {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

bool BlowUpGuardOptions::validate(Invalid* why) const {
  if (!positive(max_travel_per_step))
    return refuse(why, "max_travel_per_step", max_travel_per_step,
                  "must be > 0");
  if (!(std::isfinite(energy_factor) && energy_factor > 1.0))
    return refuse(why, "energy_factor", energy_factor, "must be > 1");
  if (!positive(reference_speed))
    return refuse(why, "reference_speed", reference_speed, "must be > 0");
  return true;
}

bool WorldOptions::validate(Invalid* why) const {
  if (!positive(dt)) return refuse(why, "dt", dt, "must be > 0");
  if (velocity_iterations < 1)
    return refuse(why, "velocity_iterations", velocity_iterations,
                  "must be >= 1");
  if (position_iterations < 1)
    return refuse(why, "position_iterations", position_iterations,
                  "must be >= 1");
  if (!non_negative(gravity))
    return refuse(why, "gravity", gravity, "must be >= 0 (it acts downwards)");
  if (!(non_negative(skin) && skin <= 0.05))
    return refuse(why, "skin", skin, "must be in [0, 0.05]");
  Invalid guard_why;
  if (!guard.validate(&guard_why)) {
    if (why) *why = renamed(guard_why, "guard." + guard_why.field);
    return false;
  }
  return true;
}

bool BoxDef::validate(Invalid* why) const {
  if (kind == BodyKind::kParticle)
    return refuse(why, "box.kind", 0, "must be static, kinematic or dynamic");
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) ||
      !std::isfinite(angle))
    return refuse(why, "box.centre", centre.x, "pose must be finite");
  if (!(std::isfinite(half_width) && half_width > 0.005))
    return refuse(why, "box.half_width", half_width, "must be > 0.005 m");
  if (!(std::isfinite(half_height) && half_height > 0.005))
    return refuse(why, "box.half_height", half_height, "must be > 0.005 m");
  if (!non_negative(friction))
    return refuse(why, "box.friction", friction, "must be >= 0");
  if (kind == BodyKind::kDynamic && !positive(density))
    return refuse(why, "box.density", density, "must be > 0");
  if (!std::isfinite(gravity_scale))
    return refuse(why, "box.gravity_scale", gravity_scale, "must be finite");
  return true;
}

bool DepositionOptions::validate(Invalid* why) const {
  if (!positive(container.width))
    return refuse(why, "container.width", container.width, "must be > 0");
  if (!non_negative(container.base_friction))
    return refuse(why, "container.base_friction", container.base_friction,
                  "must be >= 0");
  if (!non_negative(container.wall_friction))
    return refuse(why, "container.wall_friction", container.wall_friction,
                  "must be >= 0");
  if (!positive(container.wall_thickness))
    return refuse(why, "container.wall_thickness", container.wall_thickness,
                  "must be > 0");
  if (!positive(density)) return refuse(why, "density", density, "must be > 0");
  if (!non_negative(friction))
    return refuse(why, "friction", friction, "must be >= 0");
  if (!non_negative(drop_clearance))
    return refuse(why, "drop_clearance", drop_clearance, "must be >= 0");
  if (!(std::isfinite(drop_fill) && drop_fill > 0.0 && drop_fill <= 0.5))
    return refuse(why, "drop_fill", drop_fill,
                  "must be in (0, 0.5] (random discs jam near 0.55)");
  if (!positive(settle_speed))
    return refuse(why, "settle_speed", settle_speed, "must be > 0");
  if (quiet_steps < 1)
    return refuse(why, "quiet_steps", quiet_steps, "must be >= 1");
  if (!positive(rest_window))
    return refuse(why, "rest_window", rest_window, "must be > 0 s");
  if (!positive(rest_height_change))
    return refuse(why, "rest_height_change", rest_height_change, "must be > 0");
  if (max_steps < 1) return refuse(why, "max_steps", max_steps, "must be >= 1");
  return true;
}

}  // namespace rampart::dem
