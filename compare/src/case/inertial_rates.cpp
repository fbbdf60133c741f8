#include "rampart/compare/case/inertial_rates.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "rampart/compare/core/messages.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/dem/inertial_number.hpp"

namespace rampart::compare {
namespace {

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Both speeds share the bounds (0, 0.1] m/s (case_schema.cpp).
constexpr double kMaxSpeed = 0.1;

void apply_one(Case& c, const std::set<std::string>& from_file,
               const std::set<std::string>& from_overrides,
               const std::string& inertial_key, const std::string& speed_key,
               double (*speed_for)(const Case&, double)) {
  const double I = c.get_double(inertial_key);
  if (!(I > 0)) return;
  // A speed set by --set over a file's inertial number: the speed wins,
  // as any override wins over the file.
  if (from_overrides.count(speed_key) && !from_overrides.count(inertial_key)) {
    c.set(inertial_key, 0.0);
    return;
  }
  const double v = speed_for(c, I);
  const bool same_source = from_overrides.count(inertial_key)
                               ? from_overrides.count(speed_key) > 0
                               : from_file.count(speed_key) > 0;
  if (same_source) {
    const double own = c.get_double(speed_key);
    if (std::abs(own - v) > 1e-9 * v)
      throw InputError(speed_key + " = " + text(own) + " is given beside " +
                           inertial_key + " = " + text(I) + ", which gives " +
                           text(v) +
                           " m/s on this case: give the speed or the "
                           "inertial number, not both",
                       speed_key);
  }
  if (!(v > 0) || v > kMaxSpeed) {
    // An out-of-range size, height or pressure is refused under its own
    // key first: it, not the inertial number, is what is wrong.
    c.validate();
    throw InputError(inertial_key + " = " + text(I) + " gives " + speed_key +
                         " = " + text(v) +
                         " m/s on this case: the speed must be in (0, 0.1] "
                         "m/s",
                     inertial_key);
  }
  c.set(speed_key, v);
}

}  // namespace

double nominal_particle_size(const Case& c) {
  return 0.5 *
         (c.get_double("particles.size") + c.get_double("particles.size_max"));
}

double wall_velocity_for_inertial_number(const Case& c, double I) {
  const double d = nominal_particle_size(c);
  const double H0 = static_cast<double>(c.get_int("wall.height_particles")) * d;
  const double g = c.get_double("dem.gravity");
  return dem::wall_speed_for_inertial_number(I, H0, d, g);
}

double platen_velocity_for_inertial_number(const Case& c, double I) {
  const double d = nominal_particle_size(c);
  const double H =
      2.0 * static_cast<double>(c.get_int("biaxial.width_particles")) * d;
  const double p = c.get_double("biaxial.confining_pressure");
  const double rho = c.get_double("particles.density");
  return dem::platen_speed_for_inertial_number(I, H, d, p, rho);
}

void apply_inertial_numbers(Case& c, const std::set<std::string>& from_file,
                            const std::set<std::string>& from_overrides) {
  apply_one(c, from_file, from_overrides, "wall.inertial_number",
            "wall.velocity", wall_velocity_for_inertial_number);
  apply_one(c, from_file, from_overrides, "biaxial.inertial_number",
            "biaxial.platen_velocity", platen_velocity_for_inertial_number);
}

nlohmann::json loading_rate_json(const Case& c, const std::string& scene,
                                 double speed_used) {
  const std::string speed_key =
      scene == "wall" ? "wall.velocity" : "biaxial.platen_velocity";
  const std::string inertial_key = scene + ".inertial_number";
  const double I = c.get_double(inertial_key);
  nlohmann::json j = {{"speed", speed_used}, {"speed_key", speed_key}};
  j["from"] = I > 0 ? inertial_key : speed_key;
  j["inertial_number_target"] = I > 0 ? nlohmann::json(I) : nlohmann::json();
  j["speed_estimate"] = c.get_double(speed_key);
  return j;
}

void print_loading_rate(const Case& c, const std::string& scene) {
  const std::string speed_key =
      scene == "wall" ? "wall.velocity" : "biaxial.platen_velocity";
  const std::string inertial_key = scene + ".inertial_number";
  const double I = c.get_double(inertial_key);
  if (!(I > 0) || quiet()) return;
  std::fprintf(stderr,
               "rampart: %s speed about %s m/s from %s = %s (set on the "
               "%s sample)\n",
               scene.c_str(), text(c.get_double(speed_key)).c_str(),
               inertial_key.c_str(), text(I).c_str(),
               scene == "wall" ? "deposited" : "confined");
}

}  // namespace rampart::compare
