// The World itself: options, bodies from particles and fixture splitting,
// rejection of shapes Box2D cannot take, queries, the blow-up guard and
// determinism.
// Scenes are small so the whole dem suite runs in about a second; every
// tolerance says why it is what it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_scenes.hpp"

namespace rampart::dem {
namespace {

using namespace rampart::dem::test;

TEST(WorldOptions, ValidateNamesTheField) {
  WorldOptions o;
  Invalid why;
  EXPECT_TRUE(o.validate(&why)) << why;
  o.dt = -1;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message(), "dt = -1: must be > 0");
  o = {};
  o.skin = 0.2;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message(), "skin = 0.2: must be in [0, 0.05]");
  o = {};
  o.guard.energy_factor = 0.5;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("guard.energy_factor = 0.5"), std::string::npos);
  o = {};
  o.velocity_iterations = 0;
  EXPECT_THROW(World{o}, std::invalid_argument);
}

TEST(PolygonPieces, TwelveGonSplitsIntoTwoSevenGonsSharingTheBoundary) {
  const ConvexPolygon p = packing::regular_polygon_shape(12, 1.0).polygon;
  const auto pieces = split_convex_polygon(p);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].size(), 7u);
  EXPECT_EQ(pieces[1].size(), 7u);
  // Pieces use the original vertices bit for bit: the diagonal v0-v6 is
  // shared exactly, the areas add up to rounding (1e-14 relative).
  EXPECT_EQ(pieces[0][0], p[0]);
  EXPECT_EQ(pieces[0][6], p[6]);
  EXPECT_EQ(pieces[1][0], p[0]);
  EXPECT_EQ(pieces[1][1], p[6]);
  EXPECT_EQ(pieces[1][6], p[11]);
  EXPECT_NEAR(pieces[0].area() + pieces[1].area(), p.area(), 1e-14);
  for (const auto& q : pieces) EXPECT_TRUE(q.is_convex_ccw());
  // 30 vertices: ceil(28 / 6) = 5 pieces, none above 8 vertices.
  const auto many =
      split_convex_polygon(packing::regular_polygon_shape(30, 1.0).polygon);
  EXPECT_EQ(many.size(), 5u);
  for (const auto& q : many) EXPECT_LE(q.size(), 8u);
}

TEST(Particles, SplitPolygonMassAndInertiaMatchTheAnalyticValues) {
  // Box2D integrates in float: ~1e-7 relative rounding, so 1e-6 relative
  // leaves margin while still catching a missing or doubled piece.
  const double rho = 2660.0;
  World world(options_with_gravity(0.0));
  struct Case {
    const char* name;
    ParticleShape shape;
    int fixtures;
  } cases[] = {
      {"regular 12-gon", packing::regular_polygon_shape(12, 1.0), 2},
      {"random elongated 12-gon",
       packing::random_polygon_shape(12, 1.0, 1.875, 7), 2},
      {"regular 20-gon", packing::regular_polygon_shape(20, 1.0), 3},
      {"hexagon", packing::hexagon_shape(1.0), 1},
  };
  int id = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const BodyResult r =
        world.add_particle(shaped(id, c.shape, {3.0 * id, 0.0}), rho, kMu);
    ++id;
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(world.fixture_count(r.id), c.fixtures);
    const double mass = rho * c.shape.polygon.area();
    const double inertia = rho * polar_moment_about_centroid(c.shape.polygon);
    EXPECT_NEAR(world.mass(r.id) / mass, 1.0, 1e-6);
    EXPECT_NEAR(world.inertia(r.id) / inertia, 1.0, 1e-6);
  }
  // A disc: pi r^2 rho and m r^2 / 2, same float tolerance.
  const BodyResult d = world.add_particle(
      shaped(9, packing::disc_shape(0.8), {20, 0}), rho, kMu);
  ASSERT_TRUE(d.ok());
  const double m = rho * kPi * 0.16;
  EXPECT_NEAR(world.mass(d.id) / m, 1.0, 1e-6);
  EXPECT_NEAR(world.inertia(d.id) / (0.5 * m * 0.16), 1.0, 1e-6);
}

TEST(Particles, UnrepresentableShapesAreRejectedWithAMessage) {
  // Each of these would trip a Box2D assertion (abort) or silently change
  // the shape; here they must come back as errors in this process.
  World world;
  const double nan = std::nan("");
  struct Case {
    const char* name;
    Particle particle;
    const char* expect;
  } cases[] = {
      {"too small", square(11, 0.005, {0, 0}), "too small"},
      {"vertices too close",
       polygon_particle(12, {{0, 0}, {0.001, 0}, {1, 0}, {1, 1}, {0, 1}},
                        {0, 0}),
       "vertices 0 and 1 are 0.001 m apart; Box2D merges vertices closer "
       "than 0.0025 m"},
      {"zero area", polygon_particle(13, {{0, 0}, {1, 0}, {2, 0}}, {0, 0}),
       "zero or negative area"},
      {"clockwise",
       polygon_particle(14, {{0, 0}, {0, 1}, {1, 1}, {1, 0}}, {0, 0}),
       "zero or negative area"},
      {"not convex",
       polygon_particle(15, {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}, {0, 0}),
       "not convex"},
      {"two vertices", polygon_particle(16, {{0, 0}, {1, 0}}, {0, 0}),
       "at least 3"},
      {"non-finite vertex",
       polygon_particle(17, {{0, 0}, {1, nan}, {1, 1}}, {0, 0}), "not finite"},
      {"tiny disc", shaped(18, packing::disc_shape(0.002), {0, 0}),
       "disc radius 0.001 m"},
      {"non-finite position", square(19, 1.0, {nan, 0}), "non-finite position"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const BodyResult r = world.add_particle(c.particle, 2660.0, kMu);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(
        r.error.rfind("particle " + std::to_string(c.particle.id) + ": ", 0),
        0u)
        << r.error;
    EXPECT_NE(r.error.find(c.expect), std::string::npos) << r.error;
  }
  EXPECT_EQ(world.body_count(), 0);
  EXPECT_FALSE(world.add_particle(square(20, 1.0, {0, 0}), -1.0, kMu).ok());
  EXPECT_TRUE(world.add_particle(square(21, 1.0, {0, 0}), 2660.0, kMu).ok());
}

TEST(Queries, KineticEnergyRayCastAndRecordingSwitch) {
  World world(options_with_gravity(0.0));
  const BodyId floor = world.add_static_edge({-10, 0}, {10, 0}, kMu).id;
  const BodyId disc =
      world.add_particle(shaped(0, packing::disc_shape(1.0), {0, 5}), 1000, kMu)
          .id;
  world.set_velocity(disc, {3.0, 4.0}, 2.0);
  // 1/2 m v^2 + 1/2 (m r^2 / 2) w^2; float state: 1e-6 relative.
  const double m = world.mass(disc);
  EXPECT_NEAR(world.kinetic_energy() / (0.5 * m * 25 + 0.25 * m * 0.25 * 4),
              1.0, 1e-6);
  EXPECT_EQ(world.awake_count(), 1);
  world.set_velocity(disc, {0, 0}, 0);
  // Straight down through the disc: the first hit is its top at y = 5.5
  // (float: 1e-5 m).
  auto hit = world.ray_cast({0, 10}, {0, -1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->body, disc);
  EXPECT_NEAR(hit->point.y, 5.5, 1e-5);
  EXPECT_NEAR(hit->normal.y, 1.0, 1e-6);
  // Beside the disc: the floor, unless only particles count.
  hit = world.ray_cast({2, 10}, {2, -1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->body, floor);
  EXPECT_FALSE(world.ray_cast({2, 10}, {2, -1}, RayTarget::kParticlesOnly));
  EXPECT_FALSE(world.ray_cast({1, 1}, {1, 1}));  // zero length: no assert
  // Recording off: no records; on again: records come back.
  world.set_gravity(9.81);
  ASSERT_FALSE(world.run(150).failed());
  EXPECT_FALSE(world.contacts().pairs().empty());
  world.set_recording(false);
  ASSERT_FALSE(world.step().failed());
  EXPECT_TRUE(world.contacts().pairs().empty());
  world.set_recording(true);
  ASSERT_FALSE(world.step().failed());
  EXPECT_FALSE(world.contacts().pairs().empty());
}

TEST(BlowUpGuard, QuietOnASettlingPileFiresOnInjectedStates) {
  World world(options_with_gravity(9.81));
  DepositionOptions d = small_deposition(2);
  const DepositionSummary s = deposit(dodecagons(40, 2), d, &world);
  // Does not fire on a normal settling pile.
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  const BodyId victim = s.particles[7];
  // Injected NaN: caught before Box2D sees it.
  world.set_velocity(victim, {std::nan(""), 0.0});
  const long before = world.step_count();
  RunStatus r = world.step();
  EXPECT_EQ(r.kind, Termination::kBlowUp);
  EXPECT_NE(r.message.find("body " + std::to_string(victim)), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("non-finite linear velocity"), std::string::npos)
      << r.message;
  EXPECT_EQ(world.step_count(), before);
  // The world refuses to go on.
  EXPECT_EQ(world.run(10).kind, Termination::kBlowUp);
  EXPECT_EQ(world.step_count(), before);
  std::printf("[ info ] %s\n", r.message.c_str());
}

TEST(BlowUpGuard, AbsurdVelocityAndRunawayEnergy) {
  {
    World world(options_with_gravity(9.81));
    const DepositionSummary s =
        deposit(dodecagons(20, 4), small_deposition(4), &world);
    ASSERT_FALSE(s.status.failed()) << s.status.message;
    world.set_velocity(s.particles[3], {1e4, 0.0});
    const RunStatus r = world.run(5);
    EXPECT_EQ(r.kind, Termination::kBlowUp);
    EXPECT_NE(r.message.find("speed 10000 m/s"), std::string::npos)
        << r.message;
    std::printf("[ info ] %s\n", r.message.c_str());
  }
  {
    // Gravity 0, bodies at rest: the budget is M v_ref^2 / 2 only; a body
    // at 10 m/s (well within the travel limit) carries more than 10x it.
    World world(options_with_gravity(0.0));
    BodyId ids[5];
    for (int k = 0; k < 5; ++k)
      ids[k] = world.add_particle(square(k, 1.0, {2.0 * k, 0.0}), 2660, kMu).id;
    ASSERT_FALSE(world.run(3).failed());
    world.set_velocity(ids[2], {0.0, 10.0});
    const RunStatus r = world.step();
    EXPECT_EQ(r.kind, Termination::kBlowUp);
    EXPECT_NE(r.message.find("kinetic energy"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("body " + std::to_string(ids[2])),
              std::string::npos)
        << r.message;
    std::printf("[ info ] %s\n", r.message.c_str());
  }
}

// compact() makes Box2D's world again: every body's state survives bit
// for bit (the state hash reads positions, angles and velocities as float
// bits), with its kind, mass, inertia, fixtures and friction; the settled
// pile then goes on as before but for the one step without warm-started
// impulses, which moves nothing by more than a few Box2D slops.
TEST(Compact, TheWorldMadeAgainKeepsEveryBodyAndSettlesAsBefore) {
  World world(options_with_gravity(9.81));
  const DepositionSummary s =
      deposit(dodecagons(40, 3), small_deposition(3), &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  ASSERT_FALSE(world.run(60).failed());
  World twin(options_with_gravity(9.81));
  ASSERT_FALSE(
      deposit(dodecagons(40, 3), small_deposition(3), &twin).status.failed());
  ASSERT_FALSE(twin.run(60).failed());
  ASSERT_EQ(world.state_hash(), twin.state_hash());  // deterministic twins

  struct Body {
    BodyKind kind;
    double mass, inertia;
    int fixtures;
  };
  std::vector<Body> before;
  for (BodyId id = 0; id < world.body_count(); ++id)
    if (world.exists(id))
      before.push_back({world.kind(id), world.mass(id), world.inertia(id),
                        world.fixture_count(id)});
  const double ke = world.kinetic_energy();
  world.compact(4.0);
  EXPECT_EQ(world.state_hash(), twin.state_hash());
  EXPECT_EQ(world.kinetic_energy(), ke);
  std::size_t k = 0;
  for (BodyId id = 0; id < world.body_count(); ++id) {
    if (!world.exists(id)) continue;
    ASSERT_LT(k, before.size());
    EXPECT_EQ(world.kind(id), before[k].kind);
    EXPECT_EQ(world.mass(id), before[k].mass);
    EXPECT_EQ(world.inertia(id), before[k].inertia);
    EXPECT_EQ(world.fixture_count(id), before[k].fixtures);
    ++k;
  }
  EXPECT_EQ(k, before.size());
  // Friction survives: the contacts the next step makes mix the same
  // fixture frictions (Box2D's sqrt(f1 f2)) as the twin's.
  ASSERT_FALSE(world.run(120).failed());
  ASSERT_FALSE(twin.run(120).failed());
  double worst = 0;
  for (BodyId id : world.particle_bodies()) {
    const Vec2 a = world.position(id), b = twin.position(id);
    worst = std::max(worst, std::hypot(a.x - b.x, a.y - b.y));
  }
  // Box2D's linear slop is 0.005 m: a pile that settled does not move by
  // more than a few of them when its impulses are rebuilt.
  EXPECT_LT(worst, 0.02) << "largest displacement against the twin";
  EXPECT_FALSE(world.contacts().pairs().empty());
  std::printf("[ info ] largest displacement against the twin %.2g m\n", worst);
}

std::uint64_t deposition_hash(std::uint64_t seed, bool recording = true) {
  WorldOptions o = options_with_gravity(9.81);
  o.record_contacts = recording;
  World world(o);
  DepositionOptions d = small_deposition(seed, 6.0);
  d.max_steps = 1;
  const DepositionSummary s = deposit(dodecagons(30, seed), d, &world);
  EXPECT_FALSE(s.status.failed());
  EXPECT_FALSE(world.run(199).failed());
  EXPECT_EQ(world.step_count(), 200);
  return world.state_hash();
}

TEST(Determinism, SameSeedSameHashOtherSeedOtherHash) {
  const std::uint64_t a = deposition_hash(21);
  EXPECT_EQ(a, deposition_hash(21));
  EXPECT_NE(a, deposition_hash(22));
  // Recording contacts only reads the solver: the state is unchanged.
  EXPECT_EQ(a, deposition_hash(21, false));
}

TEST(Determinism, PinnedHashOfATinyScene) {
  // Pins this binary's behaviour on this toolchain (Debian 12, g++ 12,
  // Box2D 2.4.1 float): a change means the engine, its build or our use
  // of it changed, and results are no longer bit-comparable.
  World world(options_with_gravity(9.81));
  ASSERT_TRUE(world.add_static_edge({-5, 0}, {5, 0}, kMu).ok());
  ASSERT_TRUE(
      world.add_particle(square(0, 1.0, {-1.2, 0.6}, 0.1), 2660, kMu).ok());
  ASSERT_TRUE(world.add_particle(square(1, 1.0, {0.0, 0.6}), 2660, kMu).ok());
  ASSERT_TRUE(
      world
          .add_particle(shaped(2, packing::regular_polygon_shape(12, 1.0),
                               {0.3, 1.8}, 0.2),
                        2660, kMu)
          .ok());
  ASSERT_TRUE(world
                  .add_particle(shaped(3, packing::disc_shape(0.8), {1.4, 2.5}),
                                2660, kMu)
                  .ok());
  ASSERT_FALSE(world.run(200).failed());
  std::printf("[ info ] pinned scene hash 0x%016llx\n",
              static_cast<unsigned long long>(world.state_hash()));
  EXPECT_EQ(world.state_hash(), 0xeee06c1ecc362488ull);
}

}  // namespace
}  // namespace rampart::dem
