// The retaining-wall scene (Li 2020, ch. 7) on small backfills: a passive
// and an active smooth wall of dodecagons, the measurement identities
// (eq 7.7, the wall force from the contact record), invalid options and
// determinism. Scenes are a few hundred particles so the file runs in
// well under a minute on a loaded machine; gravity is raised to 1 m/s2
// (from 0.1) to shorten deposition, which also keeps the inertial number
// below 1e-3 at twice the wall speed (printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "rampart/dem/wall_scene.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/skin.hpp"
#include "rampart/packing/voronoi.hpp"
#include "test_scenes.hpp"

namespace rampart::dem {
namespace {

WallSceneOptions small_passive() {
  WallSceneOptions o;
  o.seed = 3;
  o.wall.mode = WallMode::kPassive;
  o.wall.condition = WallCondition::kB;
  o.wall.height_particles = 6;
  o.wall.width_ratio = 2.5;
  // Past the peak: K_mean peaks near d/H = 0.16 in this small backfill
  // and then swings between ~1 and ~5 (stick-slip of 237 particles);
  // travel to d/H = 0.5.
  o.wall.travel_dH = 0.5;
  o.wall.velocity = 0.012;  // I ~ 9e-4 at g = 1 m/s2, H = 7 m
  o.dem.gravity = 1.0;
  o.dem.deposition_max_steps = 6000;
  o.output.interval = 0.005;
  o.output.snapshots = {0.01};
  return o;
}

WallSceneOptions small_active() {
  WallSceneOptions o = small_passive();
  o.wall.mode = WallMode::kActive;
  o.wall.width_ratio = 1.5;
  o.wall.velocity = 0.006;
  o.wall.travel_dH = 0.015;
  o.output.interval = 0.0005;
  return o;
}

void print(const char* name, const WallResult& r) {
  const WallSummary& s = r.summary;
  std::printf(
      "%s: %s, %d particles, W %.2f m, H0 %.2f m, K_peak %.3f at d/H %.4f, "
      "K_crit %.3f, delta_crit %.2f deg, K(0.5%%) %.3f, rows %zu, steps %ld "
      "(motion %ld), %.1f s, %.2f ms/step, I %.2e\n",
      name, termination_name(r.status.kind), s.particles, s.W, s.H0, s.K_peak,
      s.d_over_h_at_peak, s.K_critical, s.delta_critical_deg,
      s.K_at_half_percent, r.rows.size(), s.steps, s.motion_steps, s.seconds,
      s.ms_per_step, r.rows.empty() ? 0.0 : r.rows.back().inertial_number);
}

TEST(WallScene, InvalidOptionsNameTheField) {
  Invalid why;
  WallSceneOptions o;
  EXPECT_TRUE(o.validate(&why)) << why;
  o.wall.friction = 1.3;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message(), "wall.friction = 1.3: must be in [0, 1]");
  o = {};
  o.wall.travel_dH = 0.0;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message().rfind("wall.travel_dH = 0", 0), 0u) << why;
  o = {};
  o.dem.dt = -1.0;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message().rfind("dem.dt", 0), 0u) << why;
  o = {};
  o.output.snapshots = {0.01, -0.5};
  EXPECT_FALSE(o.validate(&why));
  EXPECT_EQ(why.message().rfind("output.snapshots = -0.5", 0), 0u) << why;
  // The scene reports it instead of running.
  o = {};
  o.particles.density = 0.0;
  const WallResult r = run_wall_scene(o);
  EXPECT_EQ(r.status.kind, Termination::kInvalidInput);
  EXPECT_EQ(r.status.message.rfind("particles.density", 0), 0u)
      << r.status.message;
  EXPECT_TRUE(r.rows.empty());
}

TEST(WallScene, PassiveSmoothWallPeaksAboveCriticalAboveOne) {
  WallScene scene(small_passive());
  const WallResult r = scene.run();
  print("passive B", r);
  ASSERT_EQ(r.status.kind, Termination::kCompleted) << r.status.message;
  ASSERT_GT(r.rows.size(), 10u);
  const WallSummary& s = r.summary;
  EXPECT_GT(s.K_peak, s.K_critical);
  EXPECT_GT(s.K_critical, 1.0);
  EXPECT_TRUE(std::isfinite(s.delta_critical_deg));
  EXPECT_TRUE(std::isfinite(s.K_at_half_percent));
  // The travel is d/H of the backfill measured when the motion starts.
  EXPECT_NEAR(s.d_final / s.H0, scene.options().wall.travel_dH, 1e-4);

  // Eq 7.7 from the recorded P, e, H of every row.
  const double rho = scene.options().particles.density;
  const double g = scene.options().dem.gravity;
  for (const WallRow& row : r.rows) {
    ASSERT_GT(row.H, 0.0);
    EXPECT_DOUBLE_EQ(row.K,
                     2.0 * row.P * (1.0 + row.e) / (rho * g * row.H * row.H));
    EXPECT_GE(row.e, 0.0);
    EXPECT_LT(row.e, 1.0);
  }
  // The final row is the final state: P and T from the contact record.
  const World& w = scene.world();
  double fx = 0.0, fy = 0.0;
  int touching = 0;
  for (const PairContact& c : w.contacts().pairs()) {
    if (c.a == scene.wall_body() && w.kind(c.b) == BodyKind::kParticle) {
      fx += c.force_on_a.x;
      fy += c.force_on_a.y;
      touching += c.normal_force > 0.0;
    } else if (c.b == scene.wall_body() && w.kind(c.a) == BodyKind::kParticle) {
      fx -= c.force_on_a.x;
      fy -= c.force_on_a.y;
      touching += c.normal_force > 0.0;
    }
  }
  const WallRow& last = r.rows.back();
  EXPECT_GT(touching, 0);
  EXPECT_EQ(last.wall_contacts, touching);
  EXPECT_DOUBLE_EQ(last.P, -fx);
  EXPECT_DOUBLE_EQ(last.T, fy);  // passive: T is the upward force on the wall
  // Snapshot at d/H = 1 %.
  ASSERT_EQ(r.snapshots.size(), 1u);
  EXPECT_GE(r.snapshots[0].row.d_over_h, 0.01 - 1e-12);
  EXPECT_EQ(static_cast<int>(r.snapshots[0].particles.size()), s.particles);
  EXPECT_FALSE(r.snapshots[0].contacts.empty());
  // Its void-ratio grid spans [wall face, W] in cells of 2 d; cells below
  // the surface hold a settled granular e (dodecagons: well inside
  // (0, 1.5)), the top row (cut at the highest particle) is blank.
  const VoidRatioGrid& grid = r.snapshots[0].void_ratio;
  EXPECT_NEAR(grid.cell, 2.0 * scene.particle_size(), 1e-12);
  EXPECT_NEAR(grid.x1, scene.width(), 1e-12);
  ASSERT_EQ(static_cast<int>(grid.e.size()), grid.nx * grid.ny);
  EXPECT_EQ(grid.nx, static_cast<int>(
                         std::ceil((grid.x1 - grid.x0) / grid.cell - 1e-9)));
  int finite = 0;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const double e = grid.e[static_cast<std::size_t>(j) * grid.nx + i];
      if (j == grid.ny - 1) {
        EXPECT_TRUE(std::isnan(e)) << i;
      }
      if (!std::isfinite(e)) continue;
      ++finite;
      EXPECT_GT(e, 0.0);
      EXPECT_LT(e, 1.5);
    }
  EXPECT_GE(finite, grid.nx * (grid.ny - 2));
  double speed = 0;
  for (const SnapshotParticle& p : r.snapshots[0].particles)
    speed = std::max(speed, std::hypot(p.velocity.x, p.velocity.y));
  EXPECT_GT(speed, 0.0);
}

TEST(WallScene, ActiveSmoothWallBelowOne) {
  const WallResult r = run_wall_scene(small_active());
  print("active B", r);
  ASSERT_EQ(r.status.kind, Termination::kCompleted) << r.status.message;
  ASSERT_GT(r.rows.size(), 5u);
  EXPECT_LT(r.summary.K_critical, 1.0);
  EXPECT_LT(r.rows.back().K, r.rows.front().K);
  // Active: the peak is the smallest K_mean.
  EXPECT_LE(r.summary.K_peak, r.summary.K_critical);
}

TEST(WallScene, ConditionAActiveRuns) {
  WallSceneOptions o = small_active();
  o.wall.condition = WallCondition::kA;
  const WallResult r = run_wall_scene(o);
  print("active A", r);
  ASSERT_EQ(r.status.kind, Termination::kCompleted) << r.status.message;
  EXPECT_LT(r.summary.K_critical, 1.0);
}

TEST(WallScene, InSituVoronoiPackingIsPlacedNotDeposited) {
  // A 14 m x 8 m tessellation of ~1 m cells shrunk by the skin, placed
  // where it is (condition A: the retained height is the domain height).
  const packing::Rect domain{0, 0, 14, 8};
  const packing::Packing shrunk = test::skin_shrunk_voronoi(domain, 112, 0.001);
  WallSceneOptions o = small_passive();
  o.wall.condition = WallCondition::kA;
  o.wall.travel_dH = 0.0175;
  WallScene scene(o, WallBackfill::placed(shrunk));
  const WallResult r = scene.run();
  print("in-situ A", r);
  ASSERT_EQ(r.status.kind, Termination::kCompleted) << r.status.message;
  EXPECT_EQ(r.summary.particles, 112);
  EXPECT_DOUBLE_EQ(r.summary.W, 14.0);
  // No deposition: the run is the settling steps plus the motion.
  EXPECT_EQ(r.summary.steps,
            r.summary.motion_steps + o.ramp.changes * o.ramp.steps_between);
  // Void-free cells: the surface stays at the domain top (within the
  // settling under gravity) and the zone's void ratio is small.
  EXPECT_NEAR(r.rows.front().H, 8.0, 0.05);
  EXPECT_LT(r.rows.front().e, 0.02);
  EXPECT_GT(r.rows.front().P, 0.0);
}

TEST(WallScene, StopWhenSettledEndsWhereTheRuleFirstHolds) {
  // The small active backfill reaches its minimum K by d/H ~ 0.007 and
  // recovers to a steady ~0.46 (the small passive one still swings
  // between K = 1.1 and 4.7 at d/H 0.3-0.43, so no window rule settles
  // it): windows of 0.002 d/H (10 rows each) within 10 %, a travel cap
  // of d/H ~ 0.04.
  WallSceneOptions o = small_active();
  o.wall.travel_dH = 0.045;
  o.output.interval = 0.0002;
  o.stop.when_settled = true;
  o.stop.window = 0.002;
  o.stop.tolerance = 0.1;
  const WallResult r = run_wall_scene(o);
  print("active B, stop when settled", r);
  ASSERT_EQ(r.status.kind, Termination::kCompleted) << r.status.message;
  const WallSummary& s = r.summary;
  ASSERT_TRUE(s.settled);
  EXPECT_EQ(s.settled_at_d_over_h, r.rows.back().d_over_h);
  EXPECT_LT(s.d_final, o.wall.travel_dH * s.H0);
  // The rule holds at the last row and at no earlier one.
  EXPECT_TRUE(k_settled(r.rows, o.stop.window, o.stop.tolerance, true));
  for (std::size_t n = 1; n < r.rows.size(); ++n)
    ASSERT_FALSE(k_settled({r.rows.begin(), r.rows.begin() + n}, o.stop.window,
                           o.stop.tolerance, true))
        << n;
  // K_critical is the mean over the three settled windows (the row on
  // their lower edge counted in or out: d/H of the rows is only within
  // float rounding of the edge).
  const double from = s.settled_at_d_over_h - 3.0 * o.stop.window;
  auto mean_from = [&](double edge) {
    double sum = 0;
    int count = 0;
    for (const WallRow& row : r.rows)
      if (row.d_over_h >= edge) {
        sum += row.K_mean;
        ++count;
      }
    return sum / count;
  };
  const double with_edge = mean_from(from - 0.5 * o.output.interval);
  const double without_edge = mean_from(from + 0.5 * o.output.interval);
  EXPECT_TRUE(std::abs(s.K_critical - with_edge) < 1e-12 ||
              std::abs(s.K_critical - without_edge) < 1e-12)
      << s.K_critical << " " << with_edge << " " << without_edge;
  EXPECT_LT(s.K_critical, 1.0);
  EXPECT_GT(s.K_critical, s.K_peak);  // active: the peak is the minimum
}

TEST(WallScene, SameSeedSameFinalHash) {
  WallSceneOptions o = small_active();
  o.wall.travel_dH = 0.003;
  const WallResult a = run_wall_scene(o);
  const WallResult b = run_wall_scene(o);
  ASSERT_EQ(a.status.kind, Termination::kCompleted) << a.status.message;
  EXPECT_EQ(a.final_hash, b.final_hash);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].P, b.rows[i].P);
    EXPECT_EQ(a.rows[i].K, b.rows[i].K);
  }
  o.seed = 4;
  EXPECT_NE(run_wall_scene(o).final_hash, a.final_hash);
}

// dem.setup_dt and its iterations step the set-up; the test steps at
// dem.dt. A fast test after the source's set-up starts from exactly the
// backfill the source's protocol tests (the same row 0, bit for bit), and
// then moves in steps of its own dt; set up at the coarse step, the
// backfill is another one.
TEST(WallScene, TheSetUpStepsAtItsOwnStepAndTheTestAtItsOwn) {
  WallSceneOptions source = small_active();
  source.wall.travel_dH = 0.003;
  WallSceneOptions fast = source;
  fast.dem.dt = 1.0 / 30.0;
  fast.dem.velocity_iterations = 4;
  fast.dem.position_iterations = 2;
  WallSceneOptions fast_setup = fast;
  fast.dem.setup_dt = source.dem.dt;
  fast.dem.setup_velocity_iterations = source.dem.velocity_iterations;
  fast.dem.setup_position_iterations = source.dem.position_iterations;
  const WallResult a = run_wall_scene(source);
  const WallResult b = run_wall_scene(fast);
  const WallResult c = run_wall_scene(fast_setup);
  for (const WallResult* r : {&a, &b, &c})
    ASSERT_EQ(r->status.kind, Termination::kCompleted) << r->status.message;
  EXPECT_EQ(b.rows.front().H, a.rows.front().H);
  EXPECT_EQ(b.rows.front().P, a.rows.front().P);
  EXPECT_EQ(b.summary.particles, a.summary.particles);
  EXPECT_NE(c.rows.front().P, a.rows.front().P);
  const WallRow& last = b.rows.back();
  ASSERT_GT(last.step, 0);
  EXPECT_NEAR(last.time / static_cast<double>(last.step), 1.0 / 30.0, 1e-12);
  // The same travel in about half the motion steps.
  EXPECT_NEAR(static_cast<double>(b.summary.motion_steps) /
                  static_cast<double>(a.summary.motion_steps),
              0.5, 0.05);
}

}  // namespace
}  // namespace rampart::dem
