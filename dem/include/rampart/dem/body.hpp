// Body identities and definitions of the World's non-particle bodies
// (bases, walls, platens), free of Box2D types.
#pragma once

#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/geometry.hpp"

namespace rampart::dem {

using packing::Vec2;

// Dense index of a body in its World, in creation order. Ids are never
// reused: a removed body leaves a hole, so ids stay valid keys.
using BodyId = int;
inline constexpr BodyId kNoBody = -1;

enum class BodyKind {
  kParticle,   // dynamic body made from a packing particle
  kStatic,     // immovable (base, fixed walls)
  kKinematic,  // velocity-controlled, infinite mass (driven wall, platen)
  kDynamic,    // dynamic non-particle body (the heavy wall of condition A)
};

const char* body_kind_name(BodyKind kind);

// Result of adding a body: an id, or the reason the body cannot be made.
struct BodyResult {
  BodyId id = kNoBody;
  std::string error;  // names the particle id and the rule when !ok()
  bool ok() const { return id != kNoBody; }
};

// A rectangle body. Its faces are where the box is; Box2D adds the world's
// skin around them, like around particles.
struct BoxDef {
  BodyKind kind = BodyKind::kStatic;  // kStatic | kKinematic | kDynamic
  Vec2 centre;                        // m, world
  double half_width = 0.5;            // m; > 0.005 (Box2D's linear slop)
  double half_height = 0.5;           // m; > 0.005
  double angle = 0.0;                 // rad, counter-clockwise
  double friction = 0.4663;           // local friction coefficient, >= 0
  double density = 2660.0;            // kg/m2; kDynamic only, > 0
  bool fixed_rotation = false;        // kDynamic: e.g. a translating wall
  double gravity_scale = 1.0;         // kDynamic: 0 lets a wall float
  // A slow kinematic body can fall asleep with the soil it touches
  // (Box2D 2.4.1, b2Island::Solve); false keeps it, and its island, awake.
  bool allow_sleep = true;

  bool validate(Invalid* why = nullptr) const;
};

// First body along a ray.
struct RayHit {
  BodyId body = kNoBody;
  Vec2 point;           // m, world; on the polygon core (skin not included)
  Vec2 normal;          // unit outward surface normal at the hit
  double fraction = 0;  // along the ray, [0, 1]
};

enum class RayTarget { kAnyBody, kParticlesOnly };

// One Box2D contact (fixture pair) between two bodies, for tests and
// diagnostics of friction mixing and fixture splitting.
struct FixtureContact {
  double friction = 0.0;      // mixed friction cached in the contact
  double normal_force = 0.0;  // N; last solved normal impulses / dt
  int points = 0;             // manifold points
};

}  // namespace rampart::dem
