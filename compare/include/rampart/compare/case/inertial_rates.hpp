// Loading rates given as a target inertial number (`wall.inertial_number`,
// `biaxial.inertial_number`) instead of a speed.
//
// The inertial number of Li (2020), ch. 5, eq 5.2, I = gamma_dot d /
// sqrt(p / rho_s), compares the time a particle takes to rearrange under
// the pressure p with the time the loading takes to shear it by one
// radian; I well below 1e-3 keeps a test quasi-static. It is the speed's
// physically meaningful measure: the same speed is slow for a small, dense
// sample and fast for a tall one. The conversion uses the case's nominal
// geometry and pressure, which is what the scenes measure I against:
//
//   wall:    gamma_dot = v / H0, p = rho_s g H0 / 2 (the mean vertical
//            stress of the retained height), H0 = wall.height_particles x
//            d, so v = I H0 sqrt(g H0 / 2) / d;
//   biaxial: gamma_dot = v / H, p = biaxial.confining_pressure (the mean
//            stress when shearing starts), H = 2 Wc = 2 x
//            biaxial.width_particles x d, so v = I H sqrt(p / rho_s) / d
//            (d cancels: v = 2 width_particles I sqrt(p / rho_s)).
//
// d is the nominal particle size, the mid-size of a polysized range. This
// nominal speed is the case's estimate (for the step cap, the plan, the
// resolved case); the scenes themselves set the speed from the target
// when the motion starts, on the deposited backfill's H0 and d (the
// wall's surface sits up to 1.5 d above the nominal height, which moves I
// by (H0 / nominal)^1.5) and report the speed they used.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

// The nominal particle size (m): the middle of particles.size and
// particles.size_max (a monosized case's size).
double nominal_particle_size(const Case& c);

// The wall speed (m/s) that gives inertial number I on the case's nominal
// backfill.
double wall_velocity_for_inertial_number(const Case& c, double I);

// The biaxial shearing platen speed (m/s) that gives inertial number I when
// shearing starts on the case's nominal sample.
double platen_velocity_for_inertial_number(const Case& c, double I);

// Where wall.inertial_number (biaxial.inertial_number) is > 0, sets
// wall.velocity (biaxial.platen_velocity) to the speed it gives, with the
// precedence of apply_presets: a speed from --set over an inertial number
// from the file wins (and the inertial number becomes 0); an inertial
// number from --set replaces the file's speed; given side by side (both in
// the file, or both in --set) they must agree within 1e-9 relative (the
// case.resolved.toml of such a run holds both), else the case is refused
// naming the speed. A speed outside (0, 0.1] m/s is refused naming the
// inertial number. `from_file` and `from_overrides` are the keys each gave.
void apply_inertial_numbers(Case& c, const std::set<std::string>& from_file,
                            const std::set<std::string>& from_overrides);

// What a run's summary.json says of its loading rate, `scene` "wall" or
// "biaxial": {"speed": the speed the scene used, m/s; "speed_key":
// "wall.velocity" | "biaxial.platen_velocity"; "from": the inertial
// number's key or the speed's; "inertial_number_target": I or null;
// "speed_estimate": the case's speed (with a target, the nominal
// conversion above)}.
nlohmann::json loading_rate_json(const Case& c, const std::string& scene,
                                 double speed_used);

// With a target inertial number, prints "rampart: <scene> speed about ...
// m/s from <key> = I (set on the deposited sample)" to stderr, so what the
// run will do is seen before it starts; nothing otherwise.
void print_loading_rate(const Case& c, const std::string& scene);

}  // namespace rampart::compare
