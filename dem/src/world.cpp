#include "rampart/dem/world.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "polygon_pieces.hpp"
#include "world_impl.hpp"

namespace rampart::dem {

const char* body_kind_name(BodyKind kind) {
  switch (kind) {
    case BodyKind::kParticle:
      return "particle";
    case BodyKind::kStatic:
      return "static";
    case BodyKind::kKinematic:
      return "kinematic";
    case BodyKind::kDynamic:
      return "dynamic";
  }
  return "unknown";
}

namespace {

WorldOptions checked(const WorldOptions& o) {
  Invalid why;
  if (!o.validate(&why)) throw std::invalid_argument(why.message());
  return o;
}

BodyResult error(std::string message) { return {kNoBody, std::move(message)}; }

}  // namespace

World::Impl::Impl(const WorldOptions& o)
    : options(checked(o)),
      world(std::make_unique<b2World>(
          b2Vec2(0.0f, -static_cast<float>(o.gravity)))) {
  world->SetAllowSleeping(options.allow_sleeping);
  world->SetContinuousPhysics(options.continuous_physics);
}

const BodySlot& World::Impl::slot(BodyId id) const {
  if (id < 0 || id >= static_cast<BodyId>(bodies.size()) || !bodies[id].body)
    throw std::out_of_range("body " + std::to_string(id) +
                            " does not exist in this world");
  return bodies[id];
}

World::World(const WorldOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldOptions& World::options() const { return impl_->options; }

// --- bodies ------------------------------------------------------------

namespace {

// Caches mass and the moment about the centre (GetInertia() is about the
// body origin).
void cache_mass(BodySlot* s) {
  const b2Body* b = s->body;
  s->mass = b->GetMass();
  const b2Vec2 c = b->GetLocalCenter();
  s->inertia = double(b->GetInertia()) -
               s->mass * (double(c.x) * c.x + double(c.y) * c.y);
}

}  // namespace

BodyResult World::add_particle(const packing::Particle& particle,
                               double density, double friction) {
  const std::string prefix = "particle " + std::to_string(particle.id) + ": ";
  std::string why;
  if (!check_representable(particle.shape, &why)) return error(prefix + why);
  if (!std::isfinite(particle.position.x) ||
      !std::isfinite(particle.position.y) || !std::isfinite(particle.angle))
    return error(prefix + "non-finite position or angle");
  if (!(std::isfinite(density) && density > 0.0)) {
    std::ostringstream out;
    out << prefix << "density = " << density << ": must be > 0";
    return error(out.str());
  }
  if (!(std::isfinite(friction) && friction >= 0.0)) {
    std::ostringstream out;
    out << prefix << "friction = " << friction << ": must be >= 0";
    return error(out.str());
  }
  const BodyId id = static_cast<BodyId>(impl_->bodies.size());
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(particle.position);
  def.angle = static_cast<float>(particle.angle);
  def.userData.pointer = static_cast<uintptr_t>(id) + 1;
  b2Body* body = impl_->world->CreateBody(&def);

  b2FixtureDef fd;
  fd.density = static_cast<float>(density);
  fd.friction = static_cast<float>(friction);
  fd.restitution = 0.0f;
  if (particle.shape.kind == packing::ShapeKind::kDisc) {
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(particle.shape.radius);
    fd.shape = &circle;
    body->CreateFixture(&fd);
  } else {
    for (const auto& piece : split_convex_polygon(particle.shape.polygon)) {
      b2Vec2 v[b2_maxPolygonVertices];
      const int n = static_cast<int>(piece.size());
      for (int i = 0; i < n; ++i) v[i] = to_b2(piece[i]);
      b2PolygonShape shape;
      shape.Set(v, n);
      shape.m_radius = static_cast<float>(impl_->options.skin);
      fd.shape = &shape;
      body->CreateFixture(&fd);
    }
  }
  BodySlot s;
  s.body = body;
  s.kind = BodyKind::kParticle;
  s.particle_id = particle.id;
  cache_mass(&s);
  impl_->bodies.push_back(s);
  return {id, {}};
}

BodyResult World::add_box(const BoxDef& box) {
  Invalid why;
  if (!box.validate(&why)) return error(why.message());
  const BodyId id = static_cast<BodyId>(impl_->bodies.size());
  b2BodyDef def;
  def.type = box.kind == BodyKind::kStatic      ? b2_staticBody
             : box.kind == BodyKind::kKinematic ? b2_kinematicBody
                                                : b2_dynamicBody;
  def.position = to_b2(box.centre);
  def.angle = static_cast<float>(box.angle);
  def.fixedRotation = box.fixed_rotation;
  def.gravityScale = static_cast<float>(box.gravity_scale);
  def.allowSleep = box.allow_sleep;
  def.userData.pointer = static_cast<uintptr_t>(id) + 1;
  b2Body* body = impl_->world->CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(box.half_width),
                 static_cast<float>(box.half_height));
  shape.m_radius = static_cast<float>(impl_->options.skin);
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.friction = static_cast<float>(box.friction);
  fd.restitution = 0.0f;
  fd.density =
      box.kind == BodyKind::kDynamic ? static_cast<float>(box.density) : 0.0f;
  body->CreateFixture(&fd);
  BodySlot s;
  s.body = body;
  s.kind = box.kind;
  cache_mass(&s);
  impl_->bodies.push_back(s);
  return {id, {}};
}

BodyResult World::add_static_edge(Vec2 a, Vec2 b, double friction) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) ||
      !std::isfinite(b.y))
    return error("edge: end points must be finite");
  if (distance(a, b) < kLinearSlop)
    return error("edge: length " + std::to_string(distance(a, b)) +
                 " m is below Box2D's 0.005 m linear slop");
  if (!(std::isfinite(friction) && friction >= 0.0))
    return error("edge.friction = " + std::to_string(friction) +
                 ": must be >= 0");
  const BodyId id = static_cast<BodyId>(impl_->bodies.size());
  b2BodyDef def;
  def.type = b2_staticBody;
  def.userData.pointer = static_cast<uintptr_t>(id) + 1;
  b2Body* body = impl_->world->CreateBody(&def);
  b2EdgeShape edge;
  edge.SetTwoSided(to_b2(a), to_b2(b));
  // b2EdgeShape defaults to b2_polygonRadius (1 cm); the model's skin is
  // the same everywhere.
  edge.m_radius = static_cast<float>(impl_->options.skin);
  b2FixtureDef fd;
  fd.shape = &edge;
  fd.friction = static_cast<float>(friction);
  body->CreateFixture(&fd);
  BodySlot s;
  s.body = body;
  s.kind = BodyKind::kStatic;
  impl_->bodies.push_back(s);
  return {id, {}};
}

void World::remove_body(BodyId body) {
  const BodySlot& s = impl_->slot(body);
  impl_->world->DestroyBody(s.body);
  impl_->bodies[body].body = nullptr;
}

// --- settings ----------------------------------------------------------

void World::set_velocity(BodyId body, Vec2 velocity, double angular) {
  b2Body* b = impl_->slot(body).body;
  assert(b->GetType() != b2_staticBody);
  // No finiteness check on purpose: the guard reports injected NaNs
  // before the next step instead of losing them here.
  b->SetLinearVelocity(to_b2(velocity));
  b->SetAngularVelocity(static_cast<float>(angular));
  b->SetAwake(true);
}

namespace {

void set_body_friction(b2Body* b, float f) {
  for (b2Fixture* fx = b->GetFixtureList(); fx; fx = fx->GetNext())
    fx->SetFriction(f);
}

}  // namespace

void World::set_friction(BodyId body, double friction) {
  assert(std::isfinite(friction) && friction >= 0.0);
  b2Body* b = impl_->slot(body).body;
  set_body_friction(b, static_cast<float>(friction));
  for (b2ContactEdge* e = b->GetContactList(); e; e = e->next)
    e->contact->ResetFriction();
}

void World::set_particle_friction(double friction) {
  assert(std::isfinite(friction) && friction >= 0.0);
  for (const BodySlot& s : impl_->bodies)
    if (s.body && s.kind == BodyKind::kParticle)
      set_body_friction(s.body, static_cast<float>(friction));
  for (b2Contact* c = impl_->world->GetContactList(); c; c = c->GetNext())
    c->ResetFriction();
}

void World::set_gravity(double gravity) {
  assert(std::isfinite(gravity) && gravity >= 0.0);
  impl_->options.gravity = gravity;
  impl_->world->SetGravity(b2Vec2(0.0f, -static_cast<float>(gravity)));
}

double World::gravity() const { return impl_->options.gravity; }

void World::set_stepping(double dt, int velocity_iterations,
                         int position_iterations) {
  assert(std::isfinite(dt) && dt > 0.0 && velocity_iterations >= 1 &&
         position_iterations >= 1);
  impl_->options.dt = dt;
  impl_->options.velocity_iterations = velocity_iterations;
  impl_->options.position_iterations = position_iterations;
}

void World::wake_all() {
  for (const BodySlot& s : impl_->bodies)
    if (s.body && s.kind != BodyKind::kStatic) s.body->SetAwake(true);
}

void World::set_sleeping_allowed(bool allowed) {
  impl_->world->SetAllowSleeping(allowed && impl_->options.allow_sleeping);
}

void World::apply_force(BodyId body, Vec2 force, Vec2 point) {
  impl_->slot(body).body->ApplyForce(to_b2(force), to_b2(point), true);
}

void World::set_recording(bool on) {
  impl_->options.record_contacts = on;
  impl_->recorder_step = -1;
}

bool World::recording() const { return impl_->options.record_contacts; }

// --- stepping ----------------------------------------------------------

RunStatus World::step() {
  Impl& m = *impl_;
  if (m.failed) {
    RunStatus s = m.failure;
    s.steps = 0;
    return s;
  }
  std::string message;
  auto fail = [&](const char* when) {
    m.failed = true;
    m.failure.kind = Termination::kBlowUp;
    m.failure.message = when + std::to_string(m.steps + 1) + ": " + message;
    m.failure.steps = 0;
    return m.failure;
  };
  if (!m.check_state(false, &message)) return fail("before step ");
  m.world->Step(static_cast<float>(m.options.dt), m.options.velocity_iterations,
                m.options.position_iterations);
  m.last_dt = m.options.dt;
  m.time += m.options.dt;
  if (!m.check_state(true, &message)) {
    RunStatus s = fail("step ");
    s.steps = 1;
    ++m.steps;
    return s;
  }
  ++m.steps;
  return {Termination::kCompleted, {}, 1};
}

RunStatus World::run(long steps) {
  RunStatus total;
  for (long k = 0; k < steps; ++k) {
    RunStatus s = step();
    total.steps += s.steps;
    if (s.failed()) {
      s.steps = total.steps;
      return s;
    }
  }
  return total;
}

long World::step_count() const { return impl_->steps; }
double World::time() const { return impl_->time; }

// --- queries -----------------------------------------------------------

int World::body_count() const { return static_cast<int>(impl_->bodies.size()); }

bool World::exists(BodyId body) const {
  return body >= 0 && body < body_count() && impl_->bodies[body].body;
}

BodyKind World::kind(BodyId body) const { return impl_->slot(body).kind; }
int World::particle_id(BodyId body) const {
  return impl_->slot(body).particle_id;
}

std::vector<BodyId> World::particle_bodies() const {
  std::vector<BodyId> out;
  for (BodyId id = 0; id < body_count(); ++id)
    if (impl_->bodies[id].body && impl_->bodies[id].kind == BodyKind::kParticle)
      out.push_back(id);
  return out;
}

int World::fixture_count(BodyId body) const {
  int n = 0;
  for (const b2Fixture* f = impl_->slot(body).body->GetFixtureList(); f;
       f = f->GetNext())
    ++n;
  return n;
}

Vec2 World::position(BodyId body) const {
  return to_vec(impl_->slot(body).body->GetPosition());
}
Vec2 World::centre_of_mass(BodyId body) const {
  return to_vec(impl_->slot(body).body->GetWorldCenter());
}
double World::angle(BodyId body) const {
  return impl_->slot(body).body->GetAngle();
}
Vec2 World::velocity(BodyId body) const {
  return to_vec(impl_->slot(body).body->GetLinearVelocity());
}
double World::angular_velocity(BodyId body) const {
  return impl_->slot(body).body->GetAngularVelocity();
}
double World::mass(BodyId body) const { return impl_->slot(body).mass; }
double World::inertia(BodyId body) const { return impl_->slot(body).inertia; }
bool World::awake(BodyId body) const {
  return impl_->slot(body).body->IsAwake();
}

double World::top(BodyId body) const {
  const b2Body* b = impl_->slot(body).body;
  const b2Transform& xf = b->GetTransform();
  double top = -INFINITY;
  for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
    const b2Shape* shape = f->GetShape();
    switch (shape->GetType()) {
      case b2Shape::e_circle: {
        const auto* c = static_cast<const b2CircleShape*>(shape);
        top = std::max(top, double(b2Mul(xf, c->m_p).y) + c->m_radius);
        break;
      }
      case b2Shape::e_polygon: {
        const auto* p = static_cast<const b2PolygonShape*>(shape);
        for (int i = 0; i < p->m_count; ++i)
          top = std::max(top, double(b2Mul(xf, p->m_vertices[i]).y));
        break;
      }
      case b2Shape::e_edge: {
        const auto* e = static_cast<const b2EdgeShape*>(shape);
        top = std::max({top, double(b2Mul(xf, e->m_vertex1).y),
                        double(b2Mul(xf, e->m_vertex2).y)});
        break;
      }
      default:
        break;
    }
  }
  return top;
}

std::vector<std::vector<Vec2>> World::outlines(BodyId body,
                                               int circle_sides) const {
  const b2Body* b = impl_->slot(body).body;
  const b2Transform& xf = b->GetTransform();
  std::vector<std::vector<Vec2>> out;
  for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
    const b2Shape* shape = f->GetShape();
    std::vector<Vec2> outline;
    switch (shape->GetType()) {
      case b2Shape::e_circle: {
        const auto* c = static_cast<const b2CircleShape*>(shape);
        const Vec2 centre = to_vec(b2Mul(xf, c->m_p));
        for (int k = 0; k < circle_sides; ++k) {
          const double t = 2.0 * std::numbers::pi * k / circle_sides;
          outline.push_back(centre + double(c->m_radius) *
                                         Vec2{std::cos(t), std::sin(t)});
        }
        break;
      }
      case b2Shape::e_polygon: {
        const auto* p = static_cast<const b2PolygonShape*>(shape);
        for (int i = 0; i < p->m_count; ++i)
          outline.push_back(to_vec(b2Mul(xf, p->m_vertices[i])));
        break;
      }
      case b2Shape::e_edge: {
        const auto* e = static_cast<const b2EdgeShape*>(shape);
        outline.push_back(to_vec(b2Mul(xf, e->m_vertex1)));
        outline.push_back(to_vec(b2Mul(xf, e->m_vertex2)));
        break;
      }
      default:
        continue;
    }
    out.push_back(std::move(outline));
  }
  return out;
}

double World::friction(BodyId body) const {
  const b2Fixture* f = impl_->slot(body).body->GetFixtureList();
  return f ? f->GetFriction() : 0.0;
}

double World::kinetic_energy() const {
  double e = 0.0;
  for (const BodySlot& s : impl_->bodies) {
    if (!s.body || s.body->GetType() != b2_dynamicBody) continue;
    const b2Vec2& v = s.body->GetLinearVelocity();
    const double w = s.body->GetAngularVelocity();
    e += 0.5 * s.mass * (double(v.x) * v.x + double(v.y) * v.y) +
         0.5 * s.inertia * w * w;
  }
  return e;
}

int World::awake_count() const {
  int n = 0;
  for (const BodySlot& s : impl_->bodies)
    if (s.body && s.body->GetType() == b2_dynamicBody && s.body->IsAwake()) ++n;
  return n;
}

namespace {

class ClosestHit : public b2RayCastCallback {
 public:
  ClosestHit(const std::vector<BodySlot>* bodies, bool particles_only)
      : bodies_(bodies), particles_only_(particles_only) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& point,
                      const b2Vec2& normal, float fraction) override {
    const BodyId id = body_id(fixture->GetBody());
    if (particles_only_ && (*bodies_)[id].kind != BodyKind::kParticle)
      return -1.0f;  // ignore and go on
    if (!hit || fraction < hit->fraction)
      hit = RayHit{id, to_vec(point), to_vec(normal), fraction};
    return fraction;  // clip the ray: later reports are closer
  }
  std::optional<RayHit> hit;

 private:
  const std::vector<BodySlot>* bodies_;
  bool particles_only_;
};

}  // namespace

std::optional<RayHit> World::ray_cast(Vec2 from, Vec2 to,
                                      RayTarget target) const {
  const b2Vec2 p1 = to_b2(from), p2 = to_b2(to);
  if (!(b2DistanceSquared(p1, p2) > 0.0f)) return std::nullopt;
  ClosestHit cb(&impl_->bodies, target == RayTarget::kParticlesOnly);
  impl_->world->RayCast(&cb, p1, p2);
  return cb.hit;
}

const ContactRecorder& World::contacts() const { return impl_->all_contacts(); }
const ContactRecorder& World::contacts_of(BodyId body) const {
  return impl_->contacts_of(body);
}
Vec2 World::contact_force(BodyId body) const {
  return impl_->contacts_of(body).total_force(body);
}

std::vector<FixtureContact> World::fixture_contacts(BodyId a, BodyId b) const {
  const b2Body* ba = impl_->slot(a).body;
  const b2Body* bb = impl_->slot(b).body;
  std::vector<FixtureContact> out;
  for (const b2ContactEdge* e = ba->GetContactList(); e; e = e->next) {
    if (e->other != bb || !e->contact->IsTouching()) continue;
    const b2Manifold* m = e->contact->GetManifold();
    FixtureContact fc;
    fc.friction = e->contact->GetFriction();
    fc.points = m->pointCount;
    for (int i = 0; i < m->pointCount; ++i)
      fc.normal_force += m->points[i].normalImpulse / impl_->impulse_dt();
    out.push_back(fc);
  }
  return out;
}

World::StepProfile World::last_step_profile() const {
  const b2Profile& p = impl_->world->GetProfile();
  StepProfile out;
  out.step = p.step;
  out.collide = p.collide;
  out.solve = p.solve;
  out.solve_init = p.solveInit;
  out.solve_velocity = p.solveVelocity;
  out.solve_position = p.solvePosition;
  out.broadphase = p.broadphase;
  out.engine_contacts = impl_->world->GetContactCount();
  return out;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  auto mix = [&h](std::uint32_t word) {
    for (int i = 0; i < 4; ++i) {
      h ^= (word >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;  // FNV prime
    }
  };
  auto mixf = [&mix](float f) { mix(std::bit_cast<std::uint32_t>(f)); };
  for (BodyId id = 0; id < body_count(); ++id) {
    const b2Body* b = impl_->bodies[id].body;
    if (!b) continue;
    mix(static_cast<std::uint32_t>(id));
    mixf(b->GetPosition().x);
    mixf(b->GetPosition().y);
    mixf(b->GetAngle());
    mixf(b->GetLinearVelocity().x);
    mixf(b->GetLinearVelocity().y);
    mixf(b->GetAngularVelocity());
  }
  return h;
}

}  // namespace rampart::dem
