// World::compact(): Box2D's world made again in spatial order (world.hpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "rampart/dem/world.hpp"
#include "world_impl.hpp"

namespace rampart::dem {
namespace {

// A copy of `old` (type, pose, velocities, flags, user data, fixtures in
// their list order, mass) in `world`.
b2Body* copy_body(const b2Body* old, b2World* world) {
  b2BodyDef def;
  def.type = old->GetType();
  def.position = old->GetPosition();
  def.angle = old->GetAngle();
  def.linearVelocity = old->GetLinearVelocity();
  def.angularVelocity = old->GetAngularVelocity();
  def.linearDamping = old->GetLinearDamping();
  def.angularDamping = old->GetAngularDamping();
  def.allowSleep = old->IsSleepingAllowed();
  // Awake: a sleeping island's contacts would not be made again (Box2D
  // updates no contact between two sleeping bodies) and its contact
  // record would be empty until something woke it.
  def.awake = true;
  def.fixedRotation = old->IsFixedRotation();
  def.bullet = old->IsBullet();
  def.enabled = old->IsEnabled();
  def.gravityScale = old->GetGravityScale();
  def.userData = const_cast<b2Body*>(old)->GetUserData();
  b2Body* body = world->CreateBody(&def);
  // Box2D prepends each new fixture to the list: create them last to first
  // so the copy lists them in the same order.
  std::vector<const b2Fixture*> fixtures;
  for (const b2Fixture* f = old->GetFixtureList(); f; f = f->GetNext())
    fixtures.push_back(f);
  for (auto it = fixtures.rbegin(); it != fixtures.rend(); ++it) {
    const b2Fixture* f = *it;
    b2FixtureDef fd;
    fd.shape = f->GetShape();
    fd.friction = f->GetFriction();
    fd.restitution = f->GetRestitution();
    fd.restitutionThreshold = f->GetRestitutionThreshold();
    fd.density = f->GetDensity();
    fd.isSensor = f->IsSensor();
    fd.filter = f->GetFilterData();
    fd.userData = const_cast<b2Fixture*>(f)->GetUserData();
    body->CreateFixture(&fd);
  }
  if (old->GetType() == b2_dynamicBody) {
    b2MassData mass;
    old->GetMassData(&mass);
    body->SetMassData(&mass);
  }
  return body;
}

}  // namespace

void World::compact(double strip_width) {
  Impl& m = *impl_;
  const b2World& old = *m.world;
  auto fresh = std::make_unique<b2World>(old.GetGravity());
  fresh->SetAllowSleeping(old.GetAllowSleeping());
  fresh->SetWarmStarting(old.GetWarmStarting());
  fresh->SetContinuousPhysics(old.GetContinuousPhysics());
  fresh->SetSubStepping(old.GetSubStepping());
  fresh->SetAutoClearForces(old.GetAutoClearForces());

  std::vector<BodyId> others, particles;
  for (BodyId id = 0; id < static_cast<BodyId>(m.bodies.size()); ++id) {
    const BodySlot& s = m.bodies[id];
    if (!s.body) continue;
    (s.kind == BodyKind::kParticle ? particles : others).push_back(id);
  }
  const double w = strip_width > 0 ? strip_width : 1.0;
  auto strip = [&](BodyId id) {
    return std::floor(m.bodies[id].body->GetWorldCenter().x / w);
  };
  auto height = [&](BodyId id) {
    return m.bodies[id].body->GetWorldCenter().y;
  };
  std::stable_sort(particles.begin(), particles.end(), [&](BodyId a, BodyId b) {
    const double sa = strip(a), sb = strip(b);
    return sa != sb ? sa < sb : height(a) < height(b);
  });
  for (const std::vector<BodyId>* group : {&others, &particles})
    for (BodyId id : *group)
      m.bodies[id].body = copy_body(m.bodies[id].body, fresh.get());
  m.world = std::move(fresh);  // the old world and its bodies go here
  m.recorder_step = -1;
}

}  // namespace rampart::dem
