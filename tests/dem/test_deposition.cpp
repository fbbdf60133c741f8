// Preparing assemblies: deposition, trim and ramps (Li 2020, ch. 5), and an
// in-situ skin-shrunk Voronoi packing placed at rest.
// Scenes are small so the whole dem suite runs in about a second; every
// tolerance says why it is what it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "test_scenes.hpp"

namespace rampart::dem {
namespace {

using namespace rampart::dem::test;

TEST(Deposition, SettlesTrimsAndRampsGravity) {
  World world(options_with_gravity(9.81));
  DepositionOptions d = small_deposition(11);
  const DepositionSummary s = deposit(dodecagons(50, 11), d, &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  EXPECT_NE(s.status.kind, Termination::kStepLimit);
  EXPECT_EQ(s.particles.size(), 50u);
  // Random dodecagons on a circle of diameter 1, measured about their
  // centroid (off the circle's centre): a little above 1.
  EXPECT_GE(s.particle_size, 1.0);
  EXPECT_LT(s.particle_size, 1.2);
  EXPECT_DOUBLE_EQ(s.drop_bottom, 2.0 * s.particle_size);
  // Settled: everything inside the box, below the drop region.
  for (BodyId id : s.particles) {
    const Vec2 c = world.centre_of_mass(id);
    EXPECT_GT(c.x, 0.0);
    EXPECT_LT(c.x, d.container.width);
    EXPECT_GT(c.y, 0.0);
  }
  const double top = highest_particle_top(world);
  EXPECT_LT(top, s.drop_top);
  const int removed = trim(&world, 2.5);
  EXPECT_GT(removed, 0);
  EXPECT_EQ(world.particle_bodies().size(), 50u - removed);
  for (BodyId id : world.particle_bodies())
    EXPECT_LE(world.centre_of_mass(id).y, 2.5);
  const RunStatus r = ramp_gravity(&world, 0.0, {4, 5});
  ASSERT_FALSE(r.failed()) << r.message;
  EXPECT_EQ(world.gravity(), 0.0);
  // Invalid inputs are reported, not run.
  EXPECT_EQ(ramp_gravity(&world, 1.0, {0, 5}).kind, Termination::kInvalidInput);
  World narrow(options_with_gravity(9.81));
  DepositionOptions bad = small_deposition(1, 0.5);
  EXPECT_EQ(deposit(dodecagons(3, 1), bad, &narrow).status.kind,
            Termination::kInvalidInput);
  EXPECT_EQ(narrow.body_count(), 0);
}

TEST(Deposition, MethodsDefaultsSettleUnderLowGravity) {
  // As in Li (2020), ch. 5: gravity 0.1 m/s2, drop region from 10 particle
  // sizes up, deposition friction 0.1. 80 dodecagons in a 10 m box.
  World world;  // WorldOptions defaults: gravity 0.1
  DepositionOptions d;
  d.container.width = 10.0;
  d.seed = 8;
  const DepositionSummary s = deposit(dodecagons(80, 8), d, &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  EXPECT_NE(s.status.kind, Termination::kStepLimit) << s.status.message;
  // Below the drop region's bottom once settled: 80 particles of ~0.6 m2
  // fill ~6 m of a 10 m box at most.
  EXPECT_LT(highest_particle_top(world), s.drop_bottom);
  std::printf(
      "[ info ] default deposition: %s after %ld steps (%.0f s), "
      "top %.2f m, KE %.3g J\n",
      termination_name(s.status.kind), s.status.steps, world.time(),
      highest_particle_top(world), s.kinetic_energy);
}

double mean_centre_height(const World& world) {
  double moment = 0.0, mass = 0.0;
  for (BodyId id : world.particle_bodies()) {
    moment += world.mass(id) * world.centre_of_mass(id).y;
    mass += world.mass(id);
  }
  return moment / mass;
}

// The height rest rule ends a deposition once the pile's mean height
// stops moving (or once the speed rule holds, if that comes first). Here
// the speed rule is first made unreachable (a rest speed of 1e-9 m/s) so
// that the height rule alone ends the fall: it must, and on the pile the
// speed rule ends on. Tolerance: the rule allows 0.01 d between its 5 s
// windows; the pile may settle a little more after it, and 0.05 d (five
// windows' worth) bounds that here. With both, never later than speed.
TEST(Deposition, HeightRestRuleEndsOnThePileTheSpeedRuleReaches) {
  auto run = [](DepositionRest rest, double settle_speed, double* height,
                long* steps) {
    World world;  // gravity 0.1 m/s2, as in the source
    DepositionOptions d;
    d.container.width = 10.0;
    d.seed = 8;
    d.rest = rest;
    d.settle_speed = settle_speed;
    d.max_steps = 20000;
    const DepositionSummary s = deposit(dodecagons(80, 8), d, &world);
    EXPECT_FALSE(s.status.failed()) << s.status.message;
    *height = mean_centre_height(world) / s.particle_size;
    *steps = s.status.steps;
    return s.status.kind;
  };
  double by_speed = 0, by_height = 0, by_either = 0;
  long speed_steps = 0, height_steps = 0, either_steps = 0;
  const Termination speed =
      run(DepositionRest::kSpeed, 0.005, &by_speed, &speed_steps);
  const Termination height =
      run(DepositionRest::kHeight, 1e-9, &by_height, &height_steps);
  const Termination either =
      run(DepositionRest::kHeight, 0.005, &by_either, &either_steps);
  EXPECT_TRUE(speed == Termination::kKineticEnergyLow ||
              speed == Termination::kAllAsleep);
  EXPECT_TRUE(height == Termination::kHeightSteady ||
              height == Termination::kAllAsleep)
      << termination_name(height);
  EXPECT_NEAR(by_height, by_speed, 0.05);
  EXPECT_NE(either, Termination::kStepLimit);
  EXPECT_LE(either_steps, speed_steps);
  std::printf(
      "[ info ] height rule alone: %s after %ld steps, mean centre %.4f d; "
      "speed rule: %ld steps, %.4f d; either: %ld steps\n",
      termination_name(height), height_steps, by_height, speed_steps, by_speed,
      either_steps);
}

// Max particle displacement of an in-situ packing (cells placed where
// they are, static walls on the domain edges) after `steps` steps at
// gravity 0.1 m/s2.
double in_situ_displacement(const packing::Packing& cells, double skin,
                            long steps) {
  WorldOptions o = options_with_gravity(0.1);
  o.skin = skin;
  World world(o);
  const packing::Rect& d = cells.domain;
  for (const packing::Rect& r :
       {packing::Rect{d.x0 - 1, d.y0 - 1, d.x1 + 1, d.y0},
        packing::Rect{d.x0 - 1, d.y1, d.x1 + 1, d.y1 + 1},
        packing::Rect{d.x0 - 1, d.y0, d.x0, d.y1},
        packing::Rect{d.x1, d.y0, d.x1 + 1, d.y1}}) {
    BoxDef b;
    b.centre = {0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)};
    b.half_width = 0.5 * r.width();
    b.half_height = 0.5 * r.height();
    b.friction = kMu;
    EXPECT_TRUE(world.add_box(b).ok());
  }
  std::vector<std::pair<BodyId, Vec2>> start;
  for (const Particle& p : packing::particles_from_cells(cells)) {
    const BodyResult r = world.add_particle(p, 2660.0, kMu);
    EXPECT_TRUE(r.ok()) << r.error;
    if (r.ok()) start.push_back({r.id, world.position(r.id)});
  }
  EXPECT_FALSE(world.run(steps).failed());
  double worst = 0.0;
  for (const auto& [id, p0] : start)
    worst = std::max(worst, distance(world.position(id), p0));
  return worst;
}

TEST(InSitu, SkinShrunkVoronoiPackingStaysAtRest) {
  // A 6 m x 6 m tessellation (36 Halton seeds, cells ~1 m) shrunk by the
  // 1 mm skin: neighbours' rounded surfaces just touch, so the packing
  // must not explode. Tolerance 1 mm (a thousandth of a particle, a fifth
  // of Box2D's 5 mm slop): the packing only settles by float rounding
  // (exactly touching pairs can miss their first-step manifold and fall
  // g dt^2 = 3e-5 m) and the solver's residual, measured 2e-4 m here and
  // 1.1e-3 m for a 20 x 20 packing. An exploding packing moves cells by
  // centimetres: the control below, with a 1 cm skin on unshrunk cells
  // (2 cm overlaps, beyond the slop that Box2D tolerates), moves 3.6 cm.
  const packing::Rect domain{0, 0, 6, 6};
  const packing::Packing tess = test::halton_tessellation(domain, 36);
  packing::Packing shrunk;
  std::string why;
  ASSERT_TRUE(packing::shrink_by_skin(tess, 0.001, &shrunk, &why)) << why;
  const double worst = in_situ_displacement(shrunk, 0.001, 100);
  const double exploded = in_situ_displacement(tess, 0.01, 100);
  std::printf(
      "[ info ] in-situ packing: max displacement %.3g m after 100 "
      "steps (control with 2 cm overlaps: %.3g m)\n",
      worst, exploded);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(exploded, 1e-2);
}

}  // namespace
}  // namespace rampart::dem
