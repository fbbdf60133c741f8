// Settings of a DEM world (Li 2020, ch. 5): the Box2D step parameters,
// the contact skin, and the blow-up guard.
#pragma once

#include <string>

#include "rampart/base/invalid.hpp"

namespace rampart::dem {

// Every step the world checks its bodies; a failed check stops stepping
// with Termination::kBlowUp instead of letting Box2D run on NaNs (which
// can trip its assertions) or on exploded states.
//  - any body: non-finite position, angle or velocity;
//  - dynamic body: |v| dt > max_travel_per_step (Box2D clamps a step's
//    translation at b2_maxTranslation = 2 m, so a body near the clamp has
//    been flung by the solver, never by quasi-static physics);
//  - total kinetic energy above energy_factor x the energy budget
//    E = |g| M (y_hi - y_lo) + M v_ref^2 / 2, where y_hi, y_lo are the
//    highest and lowest dynamic-body centres seen so far and M the dynamic
//    mass: falling can release at most the first term, driven walls and
//    platens add at most the second.
struct BlowUpGuardOptions {
  bool enabled = true;  // off: nothing keeps a NaN from reaching Box2D
  double max_travel_per_step = 1.0;  // m; half Box2D's 2 m clamp
  double energy_factor = 10.0;       // > 1; multiple of the budget allowed
  double reference_speed = 1.0;      // m/s; above any wall/platen speed

  bool validate(Invalid* why = nullptr) const;
};

struct WorldOptions {
  double dt = 1.0 / 60.0;       // s; time step, 1/60 (default) .. 1/600
  int velocity_iterations = 8;  // per step; 8 default, up to ~100
  int position_iterations = 3;  // per step; 3 default, up to ~50
  double gravity = 0.1;         // m/s2, downwards; 0.1 deposition, 0 biaxial
  bool allow_sleeping = true;   // Box2D sleep (0.5 s below 0.01 m/s, 2 deg/s)
  // Time-of-impact sub-stepping: off, it costs ~50x in dense piles and
  // reports sub-step impulses a second time (b2World::SolveTOI).
  bool continuous_physics = false;
  double skin = 0.001;          // m; polygon/edge radius, [0, 0.05]
  bool record_contacts = true;  // contacts() on; off: always empty
  BlowUpGuardOptions guard;

  bool validate(Invalid* why = nullptr) const;
};

}  // namespace rampart::dem
