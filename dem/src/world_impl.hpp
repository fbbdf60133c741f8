// Private: the World's state behind its pimpl. Box2D lives here and in
// the dem .cpp files only.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <string>
#include <vector>

#include "rampart/dem/world.hpp"

namespace rampart::dem {

struct BodySlot {
  b2Body* body = nullptr;  // nullptr once removed
  BodyKind kind = BodyKind::kStatic;
  int particle_id = -1;
  double mass = 0.0;     // kg, cached from Box2D at creation
  double inertia = 0.0;  // kg m2 about the centre of mass
};

// Our id travels in the body's user data, offset by one so that 0 (the
// default) means "not ours".
inline BodyId body_id(const b2Body* body) {
  return static_cast<BodyId>(const_cast<b2Body*>(body)->GetUserData().pointer) -
         1;
}

inline Vec2 to_vec(const b2Vec2& v) { return {v.x, v.y}; }
inline b2Vec2 to_b2(Vec2 v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y)};
}

struct World::Impl {
  explicit Impl(const WorldOptions& o);

  // The last step's contact record (contact_collection.cpp): every
  // touching contact, or only those of one body; built on demand.
  void collect_contacts(ContactRecorder* out, BodyId only) const;
  const ContactRecorder& all_contacts() const;  // cached per step
  const ContactRecorder& contacts_of(BodyId body) const;
  // The blow-up guard (blow_up_guard.cpp): false with a message naming the
  // body and the quantity when the state is broken.
  bool check_state(bool after_step, std::string* message);
  const BodySlot& slot(BodyId id) const;

  WorldOptions options;
  // Caches of the contact record: filled on demand from Box2D's contact
  // list, never during a step.
  mutable ContactRecorder recorder;
  mutable long recorder_step = -1;  // the step `recorder` describes
  mutable ContactRecorder body_recorder;
  // Behind a pointer so that compact() can replace it with a fresh one.
  std::unique_ptr<b2World> world;
  std::vector<BodySlot> bodies;
  long steps = 0;
  double time = 0.0;  // s, the steps' dt summed
  // The dt of the last step: its impulses become forces over it, even
  // after set_stepping changed the next step's.
  double last_dt = 0.0;
  double impulse_dt() const { return last_dt > 0.0 ? last_dt : options.dt; }
  bool failed = false;
  RunStatus failure;
  // Guard memory: extreme dynamic-body heights seen so far.
  bool heights_seen = false;
  double y_lo = 0.0;
  double y_hi = 0.0;
};

}  // namespace rampart::dem
