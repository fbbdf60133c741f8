// The wall's measurement rules (K, the stop-when-settled rule, the summary
// of the rows) and the scene's measurements of its current state
// (WallScene::measure, the wall force, snapshots, frames).
#include "rampart/dem/wall_measurements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame_builder.hpp"
#include "rampart/base/angles.hpp"
#include "rampart/dem/inertial_number.hpp"
#include "rampart/dem/wall_scene.hpp"
#include "rampart/packing/descriptors.hpp"
#include "scene_skeleton.hpp"
#include "wall_constants.hpp"

namespace rampart::dem {

double earth_pressure_coefficient(double P, double e, double density,
                                  double gravity, double H) {
  if (!(H > 0.0)) return 0.0;
  return 2.0 * P * (1.0 + e) / (density * gravity * H * H);
}

bool k_settled(const std::vector<WallRow>& rows, double window,
               double tolerance, bool minimum) {
  if (rows.empty() || !(window > 0.0)) return false;
  const double end = rows.back().d_over_h;
  double peak = 0.0, d_peak = 0.0;
  bool first = true;
  for (const WallRow& r : rows) {
    if (r.d_over_h <= 0.0) continue;
    if (first || (minimum ? r.K_mean < peak : r.K_mean > peak)) {
      peak = r.K_mean;
      d_peak = r.d_over_h;
      first = false;
    }
  }
  const double start = end - 3.0 * window;
  if (first || start < d_peak - 1e-12 || start < 0.0) return false;
  double sum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (const WallRow& r : rows) {
    if (r.d_over_h <= start + 1e-12 || r.d_over_h <= 0.0) continue;
    const int w =
        std::min(2, static_cast<int>((r.d_over_h - start - 1e-12) / window));
    sum[w] += r.K_mean;
    ++count[w];
  }
  double lo = HUGE_VAL, hi = -HUGE_VAL, total = 0.0;
  for (int w = 0; w < 3; ++w) {
    if (count[w] < 3) return false;
    const double m = sum[w] / count[w];
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    total += m;
  }
  const double mean = total / 3.0;
  return mean > 0.0 && hi - lo <= tolerance * mean;
}

void summarise_rows(const std::vector<WallRow>& rows, WallSummary* s,
                    double window, bool minimum) {
  s->K_peak = 0.0;
  s->d_over_h_at_peak = 0.0;
  s->K_critical = 0.0;
  s->delta_critical_deg = 0.0;
  s->K_at_half_percent = std::numeric_limits<double>::quiet_NaN();
  if (rows.empty()) return;
  const WallRow& last = rows.back();
  s->d_final = last.d;
  s->d_over_h_final = last.d_over_h;
  bool first = true;
  for (const WallRow& r : rows) {
    if (first || (minimum ? r.K_mean < s->K_peak : r.K_mean > s->K_peak)) {
      s->K_peak = r.K_mean;
      s->d_over_h_at_peak = r.d_over_h;
      first = false;
    }
  }
  // The final plateau: rows in the last `window` of the travel.
  const double from = (1.0 - window) * last.d;
  double k_sum = 0.0, t_sum = 0.0;
  int n = 0;
  for (const WallRow& r : rows) {
    if (r.d < from) continue;
    k_sum += r.K_mean;
    t_sum += r.P_mean > 0.0 ? r.T_mean / r.P_mean : 0.0;
    ++n;
  }
  if (n > 0) {
    s->K_critical = k_sum / n;
    s->delta_critical_deg = deg(std::atan(t_sum / n));
  }
  // Serviceability reference d/H = 0.5 %.
  constexpr double kTarget = 0.005;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const WallRow& a = rows[i - 1];
    const WallRow& b = rows[i];
    if (a.d_over_h <= kTarget && b.d_over_h >= kTarget) {
      const double span = b.d_over_h - a.d_over_h;
      const double f = span > 0.0 ? (kTarget - a.d_over_h) / span : 0.0;
      s->K_at_half_percent = a.K_mean + f * (b.K_mean - a.K_mean);
      break;
    }
  }
}

// The scene's measurements of its current state.
using namespace wall_detail;

// --- measurements -------------------------------------------------------
WallRow WallScene::measure() const {
  const World& w = *world_;
  WallRow row;
  const double face = wall_face();
  const double dir = options_.wall.mode == WallMode::kPassive ? 1.0 : -1.0;
  row.d = dir * (face - face0_) + 0.0;  // no -0 at the start
  row.d_over_h = row.d / H0_;
  const double ray_top = top_ + d_;
  auto surface = [&](double x0, double x1, int rays) {
    double sum = 0.0;
    for (int i = 0; i < rays; ++i) {
      const double x = x0 + (x1 - x0) * (i + 0.5) / rays;
      const auto hit =
          w.ray_cast({x, ray_top}, {x, -0.5 * d_}, RayTarget::kParticlesOnly);
      sum += hit ? std::max(0.0, hit->point.y) : 0.0;
    }
    return sum / rays;
  };
  const double zone = kZoneSizes * d_;
  row.H = surface(face, face + zone, kZoneRays) - y_ref_;
  const double right = W_;
  const int global_rays = std::max(
      kZoneRays,
      static_cast<int>(std::ceil(kGlobalRaysPerSize * (right - face) / d_)));
  row.global_height = surface(face, right, global_rays);

  if (row.H > 0.0) {
    const packing::Rect local{face, y_ref_, face + zone, y_ref_ + row.H};
    row.e = packing::void_ratio_in(current_particles(local), local);
  }
  if (row.global_height > 0.0) {
    const packing::Rect global{face, 0.0, right, row.global_height};
    row.global_e = packing::void_ratio_in(current_particles(global), global);
  }

  const Vec2 pt = wall_force(&row.wall_contacts);
  row.P = pt.x;
  row.T = pt.y;
  row.tan_delta = row.P > 0.0 ? row.T / row.P : 0.0;
  row.P_mean = row.P;  // the caller replaces these by the interval means
  row.T_mean = row.T;
  int particle_pairs = 0;
  for (const PairContact& c : w.contacts().pairs())
    if (c.normal_force > 0.0 && w.kind(c.a) == BodyKind::kParticle &&
        w.kind(c.b) == BodyKind::kParticle)
      ++particle_pairs;
  const double rho = options_.particles.density;
  const double g = w.gravity();
  row.K = earth_pressure_coefficient(row.P, row.e, rho, g, row.H);
  row.K_mean = earth_pressure_coefficient(row.P_mean, row.e, rho, g, row.H);
  row.heave = row.H - H0_;
  const std::vector<BodyId> bodies = w.particle_bodies();
  row.coordination = bodies.empty() ? 0.0
                                    : 2.0 * particle_pairs /
                                          static_cast<double>(bodies.size());
  double ke = 0.0;
  for (BodyId id : bodies) {
    const Vec2 vel = w.velocity(id);
    const double om = w.angular_velocity(id);
    ke += 0.5 * w.mass(id) * dot(vel, vel) + 0.5 * w.inertia(id) * om * om;
  }
  row.kinetic_energy = ke;
  // p = rho_s g H0 / 2: the mean vertical stress over the retained height.
  row.inertial_number =
      inertial_number(speed_ / H0_, d_, 0.5 * rho * g * H0_, rho);
  return row;
}

Vec2 WallScene::wall_force(int* touching) const {
  const World& w = *world_;
  // The wall's own contacts: measured every step, so not the whole record.
  const ContactRecorder& rec = w.contacts_of(wall_);
  const double dir = options_.wall.mode == WallMode::kPassive ? 1.0 : -1.0;
  // Only the retained soil's contacts on the wall face count. In condition
  // B the soil under the wall base also touches the wall's bottom face and
  // is pushed by its bottom corner (with tilted normals): not the earth
  // pressure of the retained height. A pair counts when the mean of its
  // contact points lies within kFaceTolerance of the face and the
  // particle's centre of mass is at or above the wall base.
  const double face = wall_face();
  Vec2 on_wall;
  int n = 0;
  for (const PairContact& c : rec.pairs()) {
    Vec2 f;
    BodyId other = kNoBody;
    if (c.a == wall_ && w.kind(c.b) == BodyKind::kParticle) {
      f = c.force_on_a;
      other = c.b;
    } else if (c.b == wall_ && w.kind(c.a) == BodyKind::kParticle) {
      f = -1.0 * c.force_on_a;
      other = c.a;
    } else {
      continue;
    }
    if (w.centre_of_mass(other).y < y_ref_) continue;
    double x = 0.0;
    for (int k = 0; k < c.point_count; ++k)
      x += rec.points()[static_cast<std::size_t>(c.point_begin + k)].x;
    if (c.point_count > 0 && x / c.point_count < face - kFaceTolerance)
      continue;
    on_wall = on_wall + f;
    if (c.normal_force > 0.0) ++n;
  }
  if (touching) *touching = n;
  return {-on_wall.x, dir * on_wall.y};
}

int WallScene::contact_code(BodyId body) const {
  if (world_->exists(body) && world_->kind(body) == BodyKind::kParticle)
    return world_->particle_id(body);
  if (body == base_) return kBoundaryBase;
  if (body == right_) return kBoundaryRightWall;
  if (body == wall_) return kBoundaryWall;
  if (body == edge_) return kBoundaryEdge;
  if (body == pusher_) return kBoundaryPusher;
  return kBoundaryOther;
}

packing::ParticleList WallScene::current_particles(
    const packing::Rect& r) const {
  const World& w = *world_;
  packing::ParticleList list;
  for (BodyId id : w.particle_bodies()) {
    const int i = shape_index_[static_cast<std::size_t>(w.particle_id(id))];
    const packing::Particle& src = particles_[static_cast<std::size_t>(i)];
    const Vec2 pos = w.position(id);
    const double rad = bounding_radius(src.shape);
    if (pos.x + rad < r.x0 || pos.x - rad > r.x1 || pos.y + rad < r.y0 ||
        pos.y - rad > r.y1)
      continue;
    packing::Particle p = src;
    p.position = pos;
    p.angle = w.angle(id);
    list.push_back(std::move(p));
  }
  return list;
}

VoidRatioGrid WallScene::void_ratio_grid() const {
  const World& w = *world_;
  VoidRatioGrid g;
  g.x0 = wall_face();
  g.x1 = W_;
  g.cell = options_.output.void_ratio_cell * d_;
  if (!(g.x1 > g.x0)) return g;
  // The highest particle top bounds the grid.
  double top = 0.0;
  for (BodyId id : w.particle_bodies()) {
    const int i = shape_index_[static_cast<std::size_t>(w.particle_id(id))];
    top = std::max(top, w.position(id).y +
                            bounding_radius(
                                particles_[static_cast<std::size_t>(i)].shape));
  }
  if (!(top > 0.0)) return g;
  const packing::Rect region{g.x0, 0.0, g.x1, top};
  const packing::AreaGrid areas =
      packing::solid_area_grid(current_particles(region), region, g.cell);
  g.nx = areas.nx;
  g.ny = areas.ny;
  g.e.assign(areas.solid.size(), NAN);
  const double ray_top = top + d_;
  for (int i = 0; i < g.nx; ++i) {
    const packing::Rect column = areas.cell_rect(i, 0);
    double surface = ray_top;
    for (int k = 0; k < 3; ++k) {
      const double x = column.x0 + column.width() * (k + 0.5) / 3.0;
      const auto hit =
          w.ray_cast({x, ray_top}, {x, -0.5 * d_}, RayTarget::kParticlesOnly);
      surface = std::min(surface, hit ? hit->point.y : 0.0);
    }
    for (int j = 0; j < g.ny; ++j)
      if (areas.cell_rect(i, j).y1 <= surface)
        g.e[static_cast<std::size_t>(j) * g.nx + i] = areas.void_ratio(i, j);
  }
  return g;
}

WallSnapshot WallScene::snapshot(double target) const {
  const World& w = *world_;
  WallSnapshot s;
  s.d_over_h_target = target;
  for (BodyId id : w.particle_bodies()) {
    SnapshotParticle p;
    p.id = w.particle_id(id);
    const int i = shape_index_[static_cast<std::size_t>(p.id)];
    p.position = w.position(id);
    p.angle = w.angle(id);
    p.rotation = p.angle - start_angle_[static_cast<std::size_t>(i)];
    p.displacement = p.position - start_position_[static_cast<std::size_t>(i)];
    p.velocity = w.velocity(id);
    s.particles.push_back(p);
  }
  std::sort(s.particles.begin(), s.particles.end(),
            [](const SnapshotParticle& a, const SnapshotParticle& b) {
              return a.id < b.id;
            });
  const ContactRecorder& rec = w.contacts();
  for (const PairContact& c : rec.pairs()) {
    SnapshotContact sc;
    sc.a = contact_code(c.a);
    sc.b = contact_code(c.b);
    sc.normal = c.normal;
    sc.normal_force = c.normal_force;
    sc.tangent_force = c.tangent_force;
    Vec2 sum;
    for (int k = 0; k < c.point_count; ++k)
      sum = sum + rec.points()[static_cast<std::size_t>(c.point_begin + k)];
    if (c.point_count > 0) sc.point = (1.0 / c.point_count) * sum;
    s.contacts.push_back(sc);
  }
  s.void_ratio = void_ratio_grid();
  return s;
}

AssemblyFrame WallScene::frame() const {
  FrameSource src;
  src.particles = &particles_;
  src.index_of_id = &shape_index_;
  src.start_position = &start_position_;
  src.start_angle = &start_angle_;
  src.boundaries = {{base_, kBoundaryBase, "base"},
                    {right_, kBoundaryRightWall, "right_wall"},
                    {wall_, kBoundaryWall, "wall"},
                    {edge_, kBoundaryEdge, "edge"},
                    {pusher_, kBoundaryPusher, "pusher"}};
  src.code = [this](BodyId body) { return contact_code(body); };
  return build_frame(*world_, src);
}

}  // namespace rampart::dem
