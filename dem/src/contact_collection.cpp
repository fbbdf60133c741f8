// Contact records read from Box2D's contact list after a step. Every
// touching contact's manifold holds the impulses of its last solve: this
// step's for awake islands (b2ContactSolver::StoreImpulses writes them
// after the velocity iterations), the last step before sleep for sleeping
// ones. So the record is built only when asked for, and a step nobody
// measures pays nothing for it.
#include <algorithm>

#include "world_impl.hpp"

namespace rampart::dem {

namespace {

// A non-static body that is awake (static bodies never are).
bool awake_non_static(const b2Body* b) {
  return b->GetType() != b2_staticBody && b->IsAwake();
}

void add_contact(const b2Contact* c, ContactRecorder* out) {
  if (!c->IsTouching() || !c->IsEnabled()) return;
  const b2Fixture* fa = c->GetFixtureA();
  const b2Fixture* fb = c->GetFixtureB();
  if (fa->IsSensor() || fb->IsSensor()) return;
  const b2Manifold* m = c->GetManifold();
  b2WorldManifold wm;
  c->GetWorldManifold(&wm);
  const int count = std::min(m->pointCount, b2_maxManifoldPoints);
  Vec2 points[b2_maxManifoldPoints];
  double normal[b2_maxManifoldPoints];
  double tangent[b2_maxManifoldPoints];
  for (int i = 0; i < count; ++i) {
    points[i] = to_vec(wm.points[i]);
    normal[i] = m->points[i].normalImpulse;
    tangent[i] = m->points[i].tangentImpulse;
  }
  const b2Body* a = fa->GetBody();
  const b2Body* b = fb->GetBody();
  const bool held = !awake_non_static(a) && !awake_non_static(b);
  out->add_fixture_contact(body_id(a), body_id(b), to_vec(wm.normal), count,
                           points, normal, tangent, held);
}

}  // namespace

void World::Impl::collect_contacts(ContactRecorder* out, BodyId only) const {
  out->begin_step(impulse_dt());
  if (only == kNoBody) {
    for (const b2Contact* c = world->GetContactList(); c; c = c->GetNext())
      add_contact(c, out);
  } else {
    for (const b2ContactEdge* e = slot(only).body->GetContactList(); e;
         e = e->next)
      add_contact(e->contact, out);
  }
  out->end_step();
}

const ContactRecorder& World::Impl::all_contacts() const {
  if (!options.record_contacts) {
    recorder.clear();
    recorder_step = -1;
  } else if (recorder_step != steps) {
    collect_contacts(&recorder, kNoBody);
    recorder_step = steps;
  }
  return recorder;
}

const ContactRecorder& World::Impl::contacts_of(BodyId body) const {
  if (!options.record_contacts) {
    body_recorder.clear();
  } else {
    collect_contacts(&body_recorder, body);
  }
  return body_recorder;
}

}  // namespace rampart::dem
