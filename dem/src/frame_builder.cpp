#include "frame_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rampart::dem {
namespace {

// Sides of the polygon a disc is drawn as.
constexpr int kDiscSides = 32;
// A contact slides once its tangential force is within this fraction of
// the friction limit (frame.hpp).
constexpr double kSlidingMargin = 1e-2;

std::vector<Vec2> particle_outline(const packing::Particle& shape, Vec2 at,
                                   double angle) {
  std::vector<Vec2> out;
  if (shape.shape.kind == packing::ShapeKind::kDisc) {
    for (int k = 0; k < kDiscSides; ++k) {
      const double t = angle + 2.0 * std::numbers::pi * k / kDiscSides;
      out.push_back(at + shape.shape.radius * Vec2{std::cos(t), std::sin(t)});
    }
    return out;
  }
  packing::Particle posed = shape;
  posed.position = at;
  posed.angle = angle;
  return posed.world_polygon().vertices();
}

Vec2 mean_point(const ContactRecorder& rec, const PairContact& c) {
  Vec2 sum;
  for (int k = 0; k < c.point_count; ++k)
    sum = sum + rec.points()[static_cast<std::size_t>(c.point_begin + k)];
  return c.point_count > 0 ? (1.0 / c.point_count) * sum : sum;
}

}  // namespace

std::vector<int> index_by_id(const packing::ParticleList& particles) {
  int max_id = -1;
  for (const auto& p : particles) max_id = std::max(max_id, p.id);
  std::vector<int> index(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles[i].id >= 0)
      index[static_cast<std::size_t>(particles[i].id)] = static_cast<int>(i);
  return index;
}

AssemblyFrame build_frame(const World& w, const FrameSource& src) {
  AssemblyFrame f;
  const ContactRecorder& rec = w.contacts();
  const std::vector<int> touching = rec.contact_numbers(w.body_count());
  // Each particle's sum of l (x) f over its contacts carrying a force (as
  // the biaxial's mean particle stress counts them).
  std::vector<Tensor2> moment(static_cast<std::size_t>(w.body_count()));
  auto add_moment = [&](BodyId body, Vec2 point, Vec2 force) {
    const Vec2 l = point - w.centre_of_mass(body);
    Tensor2& m = moment[static_cast<std::size_t>(body)];
    m.xx += l.x * force.x;
    m.xy += l.x * force.y;
    m.yx += l.y * force.x;
    m.yy += l.y * force.y;
  };
  for (const PairContact& c : rec.pairs()) {
    const Vec2 point = mean_point(rec, c);
    const bool pa = w.kind(c.a) == BodyKind::kParticle;
    const bool pb = w.kind(c.b) == BodyKind::kParticle;
    if (c.normal_force > 0.0) {
      if (pa) add_moment(c.a, point, c.force_on_a);
      if (pb) add_moment(c.b, point, -1.0 * c.force_on_a);
    }
    FrameContact fc;
    fc.a = src.code(c.a);
    fc.b = src.code(c.b);
    fc.from = pa ? w.position(c.a) : point;
    fc.to = pb ? w.position(c.b) : point;
    fc.point = point;
    fc.normal = c.normal;
    fc.normal_force = c.normal_force;
    fc.tangent_force = c.tangent_force;
    fc.friction = std::sqrt(w.friction(c.a) * w.friction(c.b));
    if (!(c.normal_force > 0.0))
      fc.state = ContactState::kOpen;
    else if (std::abs(c.tangent_force) >=
             (1.0 - kSlidingMargin) * fc.friction * c.normal_force)
      fc.state = ContactState::kSliding;
    f.contacts.push_back(fc);
  }
  for (BodyId id : w.particle_bodies()) {
    FrameParticle p;
    p.id = w.particle_id(id);
    const int i = (*src.index_of_id)[static_cast<std::size_t>(p.id)];
    const packing::Particle& shape =
        (*src.particles)[static_cast<std::size_t>(i)];
    p.centroid = w.position(id);
    p.angle = w.angle(id);
    p.outline = particle_outline(shape, p.centroid, p.angle);
    p.velocity = w.velocity(id);
    p.angular_velocity = w.angular_velocity(id);
    if (src.start_position && !src.start_position->empty()) {
      p.displacement =
          p.centroid - (*src.start_position)[static_cast<std::size_t>(i)];
      p.rotation = p.angle - (*src.start_angle)[static_cast<std::size_t>(i)];
    }
    p.area = shape.shape.area();
    if (p.area > 0.0) {
      const Tensor2& m = moment[static_cast<std::size_t>(id)];
      const double k = -1.0 / p.area;
      p.stress = {k * m.xx, k * m.xy, k * m.yx, k * m.yy};
    }
    p.coordination = touching[static_cast<std::size_t>(id)];
    f.particles.push_back(std::move(p));
  }
  std::sort(f.particles.begin(), f.particles.end(),
            [](const FrameParticle& a, const FrameParticle& b) {
              return a.id < b.id;
            });
  for (const FrameBody& b : src.boundaries) {
    if (b.body == kNoBody || !w.exists(b.body)) continue;
    FrameBoundary fb;
    fb.code = b.code;
    fb.name = b.name;
    fb.outlines = w.outlines(b.body);
    fb.velocity = w.velocity(b.body);
    fb.force = rec.total_force(b.body);
    f.boundaries.push_back(std::move(fb));
  }
  return f;
}

}  // namespace rampart::dem
