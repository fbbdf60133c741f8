// Deposition (Li 2020, ch. 5): particles dropped into a rectangular box and
// left to settle, and the trim of what lies above the container height.
//
// Stages: validate -> container (base and side walls) -> place the
// particles at random non-overlapping positions in the drop region ->
// add them -> step until all asleep, the kinetic-energy criterion, the
// step limit or a blow-up -> summary.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/dem/body.hpp"
#include "rampart/dem/run_status.hpp"
#include "rampart/dem/scene_options.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dem {

// A box of inner width W on a base at y = 0, x in [0, W]. Side walls rise
// to the top of the drop region.
struct Container {
  double width = 20.0;            // m; inner width W
  double base_friction = 0.4663;  // base's local friction, >= 0
  double wall_friction = 0.0;     // side walls; frictionless for deposition
  double wall_thickness = 1.0;    // m; > 0
};

// The rest criterion (`rest`):
//  - speed: Box2D sleep of every body, or the mass-weighted rms speed
//    sqrt(2 KE / M) below settle_speed for quiet_steps consecutive steps;
//  - height: the speed rule, or, whichever holds first, the mass-weighted
//    mean height of the particle centres, averaged over consecutive
//    windows of rest_window seconds, changing by less than
//    rest_height_change x d between two windows (d the mean bounding
//    diameter). It ignores the slow vertical "breathing" of a tall settled
//    pile, which the speed rule alone waits out (scene_options.hpp).
// Either criterion is armed only after the free-fall time of the
// highest particle to the base, so that the slow start under low gravity
// (0.1 m/s2 in the source) is not taken for rest. Under a gravity so low
// that a particle falling from rest stays below Box2D's sleep speed
// (0.01 m/s) for its sleep time (0.5 s), i.e. g < 0.04 m/s2 with a factor
// of two, it would fall asleep in the air and never land: sleeping is
// then off until the free-fall time.
struct DepositionOptions {
  Container container;
  double density = 2660.0;      // kg/m2 (per m thickness), > 0
  double friction = 0.1;        // inter-particle during deposition, >= 0
  std::uint64_t seed = 1;       // positions and orientations derive from it
  double drop_clearance = 10;   // particle sizes from base to drop region
  double drop_fill = 0.4;       // bounding-circle area fraction, (0, 0.5]
  double settle_speed = 0.005;  // m/s; half Box2D's sleep speed
  int quiet_steps = 60;         // consecutive steps below settle_speed
  DepositionRest rest = DepositionRest::kSpeed;
  double rest_window = 5.0;          // s of simulated time, > 0
  double rest_height_change = 0.01;  // fraction of d, > 0
  long max_steps = 200000;           // step limit

  bool validate(Invalid* why = nullptr) const;
};

struct DepositionSummary {
  // kAllAsleep | kKineticEnergyLow | kHeightSteady | kStepLimit | failure
  RunStatus status;
  std::vector<BodyId> particles;  // body of each input particle, in order
  BodyId base = kNoBody;
  BodyId left_wall = kNoBody;
  BodyId right_wall = kNoBody;
  double particle_size = 0.0;  // m; mean bounding-circle diameter
  double drop_bottom = 0.0;    // m; drop region [drop_bottom, drop_top]
  double drop_top = 0.0;
  double kinetic_energy = 0.0;  // J at the end
};

// Adds the container and the particles to `world` (whose gravity must be
// > 0) and lets them settle. The particles' positions and angles are
// replaced by the random placement; their shapes and ids are kept.
DepositionSummary deposit(const packing::ParticleList& particles,
                          const DepositionOptions& options, World* world);

// Removes the particles whose centre of mass lies above `height` (m);
// returns how many.
int trim(World* world, double height);

// Top of the highest particle (m): the highest point of its shape
// (polygon vertices or disc top), or -infinity without particles.
double highest_particle_top(const World& world);

}  // namespace rampart::dem
