// The contact recorder and friction: forces against weight, one record per
// body pair across split fixtures, Box2D's sqrt friction mixing on a
// slope, and friction changes reaching existing contacts.
// Scenes are small so the whole dem suite runs in about a second; every
// tolerance says why it is what it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "test_scenes.hpp"

namespace rampart::dem {
namespace {

using namespace rampart::dem::test;

TEST(Contacts, RestingPileBaseReactionEqualsItsWeight) {
  // Frictionless side walls carry no vertical load, so at rest the base
  // holds the whole weight. 1 %: the solver's 8 iterations leave a small
  // unbalanced impulse in the last solve (measured ~0.05 %).
  const double g = 9.81;
  World world(options_with_gravity(g));
  const DepositionSummary s =
      deposit(dodecagons(60, 3), small_deposition(3), &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  ASSERT_NE(s.status.kind, Termination::kStepLimit) << s.status.message;
  double weight = 0.0;
  for (BodyId id : s.particles) weight += world.mass(id) * g;
  auto base_reaction = [&] {
    double sum = 0.0;
    for (const PairContact& p : world.contacts().pairs())
      if (p.a == s.base || p.b == s.base) sum += p.normal_force;
    return sum;
  };
  const double settled = base_reaction();
  EXPECT_NEAR(settled / weight, 1.0, 0.01);
  // Resultant from total_force on the base agrees (vertical, downward).
  const Vec2 f = world.contact_force(s.base);
  EXPECT_NEAR(-f.y / weight, 1.0, 0.01);
  // Later steps of the asleep (or quiet) pile keep reporting the load:
  // sleeping contacts come from their last solve.
  ASSERT_FALSE(world.run(20).failed());
  EXPECT_NEAR(base_reaction() / weight, 1.0, 0.01);
  std::printf(
      "[ info ] base reaction / weight = %.6f (settled, %s after %ld "
      "steps), %.6f 20 steps later\n",
      settled / weight, termination_name(s.status.kind), s.status.steps,
      base_reaction() / weight);
}

TEST(Contacts, OneBodysRecordIsItsPartOfTheWholeRecord) {
  // contacts_of(body) reads only that body's Box2D contacts; it must give
  // exactly the whole record's pairs with that body (same forces, same
  // points, bit for bit: the same manifolds summed in the same order), and
  // reading the whole record twice in a step gives the same record.
  World world(options_with_gravity(9.81));
  const DepositionSummary s =
      deposit(dodecagons(60, 5), small_deposition(5), &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  ASSERT_FALSE(world.run(5).failed());
  const std::vector<PairContact> all = world.contacts().pairs();
  const std::vector<Vec2> all_points = world.contacts().points();
  EXPECT_EQ(world.contacts().pairs().size(), all.size());
  for (BodyId body : {s.base, s.particles.front(), s.particles.back()}) {
    const ContactRecorder& mine = world.contacts_of(body);
    std::size_t expected = 0;
    for (const PairContact& p : all) {
      if (p.a != body && p.b != body) continue;
      ++expected;
      const PairContact* q = mine.find(p.a, p.b);
      ASSERT_NE(q, nullptr);
      EXPECT_EQ(q->normal_force, p.normal_force);
      EXPECT_EQ(q->tangent_force, p.tangent_force);
      EXPECT_EQ(q->force_on_a.x, p.force_on_a.x);
      EXPECT_EQ(q->force_on_a.y, p.force_on_a.y);
      ASSERT_EQ(q->point_count, p.point_count);
      for (int k = 0; k < p.point_count; ++k)
        EXPECT_EQ(mine.points()[q->point_begin + k].x,
                  all_points[p.point_begin + k].x);
    }
    EXPECT_EQ(mine.pairs().size(), expected);
  }
}

TEST(Contacts, SplitTwelveGonCountsEachNeighbourOnce) {
  // Three flat-bottomed regular 12-gons in a row on a frictionless 10 deg
  // slope, sliding against a stop wall: the middle one presses on the
  // base through both of its fixtures (the bottom edge v0-v1 is in one
  // piece, vertex v0 also ends the other), and on its two neighbours.
  WorldOptions o = options_with_gravity(9.81);
  World world(o);
  const double slope = 10.0 * kPi / 180.0;
  auto place = [&](Vec2 local) { return rot(local, slope); };
  BoxDef base;
  base.centre = place({4.0, -0.5});
  base.half_width = 6.0;
  base.half_height = 0.5;
  base.angle = slope;
  base.friction = 0.0;
  const BodyId base_id = world.add_box(base).id;
  BoxDef stop;
  stop.centre = place({-0.5, 1.5});
  stop.half_width = 0.5;
  stop.half_height = 1.5;
  stop.angle = slope;
  stop.friction = 0.0;
  const BodyId stop_id = world.add_box(stop).id;
  const ParticleShape gon = packing::regular_polygon_shape(12, 1.0);
  const double inradius = 0.5 * std::cos(kPi / 12.0);
  const double skin = o.skin;
  const double turn = 255.0 * kPi / 180.0;  // edge v0-v1 at the bottom
  BodyId gons[3];
  for (int k = 0; k < 3; ++k) {
    const Vec2 local{
        inradius + 2 * skin + 0.001 + k * (2 * inradius + 2 * skin + 0.001),
        inradius + 2 * skin};
    const BodyResult r = world.add_particle(
        shaped(k, gon, place(local), turn + slope), 2660, 0.0);
    ASSERT_TRUE(r.ok()) << r.error;
    gons[k] = r.id;
  }
  ASSERT_FALSE(world.run(120).failed());
  const BodyId middle = gons[1];
  EXPECT_EQ(world.fixture_count(middle), 2);
  EXPECT_EQ(world.fixture_contacts(middle, base_id).size(), 2u)
      << "the scene must make both fixtures touch the base";
  const PairContact* on_base = world.contacts().find(middle, base_id);
  ASSERT_NE(on_base, nullptr);
  EXPECT_EQ(on_base->fixture_contacts, 2);
  // Frictionless, flush faces: the base carries m g cos(slope); 1 % for
  // the solver's unconverged residual.
  EXPECT_NEAR(
      on_base->normal_force / (world.mass(middle) * 9.81 * std::cos(slope)),
      1.0, 0.01);
  std::set<std::pair<BodyId, BodyId>> seen;
  for (const PairContact& p : world.contacts().pairs())
    EXPECT_TRUE(seen.insert({p.a, p.b}).second) << p.a << "-" << p.b;
  const std::vector<int> z =
      world.contacts().contact_numbers(world.body_count());
  EXPECT_EQ(z[gons[0]], 3);  // stop wall, base, middle
  EXPECT_EQ(z[middle], 3);   // base (once, from two fixtures), two sides
  EXPECT_EQ(z[gons[2]], 2);  // base, middle
  EXPECT_EQ(z[stop_id], 1);
}

TEST(Contacts, BlockOnInclineSlidesOnlyAboveTheMixedFriction) {
  // Box2D mixes sqrt(mu_block mu_plane); every case mixes to 0.4663
  // (25.0 deg). The unequal pair separates sqrt from the mean (0.56,
  // 29.2 deg) and from the minimum (0.25, 14 deg). Over 120 steps (2 s)
  // a sliding block accelerates at g (sin - mu cos) ~ 0.57 m/s2 at 28 deg
  // and covers ~1.1 m; a sticking one moves only in the first step's
  // unconverged solve (measured 3e-5 m). Thresholds: stick < 1e-4 m,
  // slide > 0.5 m.
  struct Case {
    double mu_block, mu_plane, slope_deg;
    bool slides;
  } cases[] = {
      {kMu, kMu, 22.0, false},
      {kMu, kMu, 28.0, true},
      {0.25, kMu * kMu / 0.25, 22.0, false},
      {0.25, kMu * kMu / 0.25, 28.0, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(testing::Message()
                 << "mu " << c.mu_block << " on " << c.mu_plane << ", "
                 << c.slope_deg << " deg");
    World world(options_with_gravity(9.81));
    const double a = c.slope_deg * kPi / 180.0;
    BoxDef plane;
    plane.half_width = 20.0;
    plane.half_height = 0.5;
    plane.angle = a;
    plane.friction = c.mu_plane;
    ASSERT_TRUE(world.add_box(plane).ok());
    // Faces 1 mm apart, inside the 2 mm of the two skins: placed exactly
    // at the skin distance, float rounding of the rotated pose can leave
    // the pair without a manifold on the first step, and the block then
    // falls freely for one step (g dt^2 = 2.7 mm).
    const Vec2 start = rot({0.0, 0.5 + 0.5 + world.options().skin}, a);
    const BodyId block =
        world.add_particle(square(1, 1.0, start, a), 2660.0, c.mu_block).id;
    ASSERT_FALSE(world.run(120).failed());
    // Down-slope travel, and travel into the plane (which Box2D would
    // allow up to its 5 mm linear slop before pushing back).
    const Vec2 d = world.position(block) - start;
    const double moved = -dot(d, rot({1.0, 0.0}, a));
    const double sank = -dot(d, rot({0.0, 1.0}, a));
    std::printf(
        "[ info ] mu %.4f on %.4f at %.0f deg: slid %.3g m, sank "
        "%.3g m\n",
        c.mu_block, c.mu_plane, c.slope_deg, moved, sank);
    EXPECT_LT(std::abs(sank), 1e-4);
    if (c.slides)
      EXPECT_GT(moved, 0.5);
    else
      EXPECT_LT(std::abs(moved), 1e-4);
  }
}

TEST(Contacts, FrictionRampReachesExistingContacts) {
  // After the ramp every existing contact must use the new mixed
  // friction (Box2D caches it per contact; set_particle_friction resets
  // it). 1e-6: float sqrt(f1 f2) rounding.
  World world(options_with_gravity(9.81));
  DepositionOptions d = small_deposition(5);
  d.friction = 0.1;
  d.container.base_friction = 0.3;
  const DepositionSummary s = deposit(dodecagons(40, 5), d, &world);
  ASSERT_FALSE(s.status.failed()) << s.status.message;
  auto check_all = [&](double fp, double fb, const char* when) {
    int checked = 0;
    for (BodyId a : s.particles) {
      for (BodyId b : s.particles)
        if (a < b)
          for (const FixtureContact& c : world.fixture_contacts(a, b)) {
            EXPECT_NEAR(c.friction, fp, 1e-6) << when;
            ++checked;
          }
      for (const FixtureContact& c : world.fixture_contacts(a, s.base)) {
        EXPECT_NEAR(c.friction, std::sqrt(fp * fb), 1e-6) << when;
        ++checked;
      }
    }
    return checked;
  };
  EXPECT_GT(check_all(0.1, 0.3, "before"), 40);
  const RunStatus r = ramp_friction(&world, 0.1, kMu, {5, 10});
  ASSERT_FALSE(r.failed()) << r.message;
  EXPECT_EQ(r.steps, 50);
  EXPECT_GT(check_all(kMu, 0.3, "after ramp"), 40);
  // A single body's local friction (the wall's tan delta_w) re-mixes too.
  world.set_friction(s.base, 0.0);
  for (BodyId a : s.particles)
    for (const FixtureContact& c : world.fixture_contacts(a, s.base))
      EXPECT_EQ(c.friction, 0.0);
}

}  // namespace
}  // namespace rampart::dem
