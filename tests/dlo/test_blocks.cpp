// Rigid-block limit analysis against hand-derived collapse loads and
// mechanisms, on every LP backend, and on in-situ packings.
//
// Hand derivations (associated flow, no cohesion, so no energy is
// dissipated and the collapse load is the work done against gravity by a
// mechanism in which the load does unit work):
//  - block on a plane inclined at alpha, pushed down the slope: the load
//    holding the limit is W (mu cos alpha - sin alpha), zero exactly at
//    tan alpha = mu;
//  - a tall block b x h pushed sideways at its top with friction high
//    enough: it topples about its far toe when lambda h = W b / 2;
//  - a Coulomb wedge cut into two blocks, sliding on a plane at theta
//    against a wall of friction mu_w: both move together at
//    beta = theta + phi, lambda = W tan(beta) / (1 - mu_w tan(beta));
//  - a running-bond wall whose top course is pushed by a smooth plate: the
//    top course slides over the bed joint below, lambda = mu W_course,
//    velocity (1, mu), the rest at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rampart/dlo/block_wall.hpp"
#include "rampart/dlo/blocks.hpp"
#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/voronoi.hpp"

namespace rampart::dlo {
namespace {

constexpr double kMu = 0.4663;  // the DEM's inter-particle friction
const char* const kBackends[] = {"ipm", "glpk", "ipopt"};

double deg(double d) { return d * std::numbers::pi / 180.0; }

ConvexPolygon polygon(std::vector<Vec2> v) {
  return ConvexPolygon(std::move(v));
}

Vec2 rotated(Vec2 a, double angle) {
  return {a.x * std::cos(angle) - a.y * std::sin(angle),
          a.x * std::sin(angle) + a.y * std::cos(angle)};
}

BlockInterface interface(int a, int b, Vec2 p, Vec2 q, Vec2 normal, double mu) {
  BlockInterface f;
  f.a = a;
  f.b = b;
  f.p = p;
  f.q = q;
  f.normal = normal;
  f.friction = mu;
  return f;
}

BlockResult solve_with(const BlockProblem& p, const char* solver) {
  BlockSolveOptions o;
  o.solver = solver;
  return solve_blocks(p, o);
}

// A slab 1 m long and 0.2 m thick on a plane through the origin at alpha,
// pushed down the slope at its centroid.
BlockProblem block_on_slope(double alpha) {
  BlockProblem p;
  std::vector<Vec2> v;
  for (Vec2 c : {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 0.2}, Vec2{0, 0.2}})
    v.push_back(rotated(c, alpha));
  p.blocks.push_back(polygon(v));
  BlockInterface f;
  f.a = 0;
  f.b = kGroundBody;
  f.p = v[0];
  f.q = v[1];
  f.normal = rotated({0, 1}, alpha);
  f.friction = kMu;
  p.interfaces.push_back(f);
  p.live_loads.push_back({0, rotated({-1, 0}, alpha), p.blocks[0].centroid()});
  return p;
}

TEST(Blocks, BlockOnAnInclinedPlaneSlidesExactlyAtTanAlphaEqualsMu) {
  const double weight = 0.2;  // area 0.2 m2, unit weight 1
  for (const char* solver : kBackends)
    for (double alpha : {deg(5), deg(15), std::atan(kMu), deg(30)}) {
      const BlockResult r = solve_with(block_on_slope(alpha), solver);
      ASSERT_TRUE(r.ok()) << solver << ": " << r.message;
      const double expected =
          weight * (kMu * std::cos(alpha) - std::sin(alpha));
      EXPECT_NEAR(r.lambda, expected, 1e-6 * weight)
          << solver << " alpha " << alpha;
      // The slab slides down the slope lifting off at mu (associated flow).
      const Vec2 v = r.motion[0].velocity;
      const Vec2 expected_v =
          rotated({-1, 0}, alpha) + kMu * rotated({0, 1}, alpha);
      EXPECT_NEAR(v.x, expected_v.x, 1e-6) << solver;
      EXPECT_NEAR(v.y, expected_v.y, 1e-6) << solver;
      EXPECT_NEAR(r.motion[0].spin, 0.0, 1e-6) << solver;
      EXPECT_NEAR(r.interfaces[0].sliding, 1.0, 1e-6);  // along (-n_y, n_x)
      EXPECT_NEAR(r.interfaces[0].opening, kMu, 1e-6);
    }
  // The sign change sits exactly at the friction angle.
  const BlockResult steeper =
      solve_blocks(block_on_slope(std::atan(kMu) + 1e-3));
  EXPECT_LT(steeper.lambda, 0.0);
}

TEST(Blocks, TallBlockTopplesAtTheAnalyticLoad) {
  const double b = 1.0, h = 4.0, mu = 0.8;  // sliding would need 0.8 W
  BlockProblem p;
  p.blocks.push_back(polygon({{0, 0}, {b, 0}, {b, h}, {0, h}}));
  BlockInterface f;
  f.a = 0;
  f.p = {0, 0};
  f.q = {b, 0};
  f.friction = mu;
  p.interfaces.push_back(f);
  p.live_loads.push_back({0, {1, 0}, {0, h}});
  const double weight = b * h;
  for (const char* solver : kBackends) {
    const BlockResult r = solve_with(p, solver);
    ASSERT_TRUE(r.ok()) << solver << ": " << r.message;
    EXPECT_NEAR(r.lambda, weight * b / (2 * h), 1e-6 * weight) << solver;
    // Rotation about the far toe (b, 0): clockwise, the toe at rest.
    const BlockMotion& m = r.motion[0];
    EXPECT_LT(m.spin, 0.0);
    const Vec2 c = p.blocks[0].centroid();
    EXPECT_NEAR(m.velocity.x - m.spin * (0 - c.y), 0.0, 1e-6) << solver;
    EXPECT_NEAR(m.velocity.y + m.spin * (b - c.x), 0.0, 1e-6) << solver;
  }
}

TEST(Blocks, TwoBlockWedgeAgainstAWallEqualsTheCoulombWedge) {
  const double h = 2.0, theta = deg(30), mu_w = 0.2;
  const double L = h / std::tan(theta);
  const Vec2 O{0, 0}, A{0, h}, B{L, h}, P{L / 2, h / 2}, Q{L / 2, h};
  BlockProblem p;
  p.blocks.push_back(polygon({O, P, Q, A}));  // against the wall
  p.blocks.push_back(polygon({P, B, Q}));
  const Vec2 base_normal{-std::sin(theta), std::cos(theta)};
  auto add = [&](int a, int b, Vec2 from, Vec2 to, Vec2 n, double mu) {
    p.interfaces.push_back(interface(a, b, from, to, n, mu));
  };
  add(0, kGroundBody, O, P, base_normal, kMu);
  add(1, kGroundBody, P, B, base_normal, kMu);
  add(0, 1, P, Q, {-1, 0}, kMu);  // compression pushes block 0 leftwards
  add(0, kDrivenBody, A, O, {1, 0}, mu_w);
  const double weight = L * h / 2;
  const double beta = theta + std::atan(kMu);
  const double expected = weight * std::tan(beta) / (1 - mu_w * std::tan(beta));
  for (const char* solver : kBackends) {
    const BlockResult r = solve_with(p, solver);
    ASSERT_TRUE(r.ok()) << solver << ": " << r.message;
    EXPECT_NEAR(r.lambda / expected, 1.0, 1e-6) << solver;
    // One rigid wedge moving at beta, the cut between the blocks idle.
    for (const BlockMotion& m : r.motion) {
      EXPECT_NEAR(std::atan2(m.velocity.y, m.velocity.x), beta, 1e-6);
      EXPECT_NEAR(m.spin, 0.0, 1e-6);
    }
    EXPECT_NEAR(r.interfaces[2].sliding, 0.0, 1e-6);
    EXPECT_NEAR(r.interfaces[2].opening, 0.0, 1e-6);
  }
}

// Running bond, bricks 2 m x 1 m, two bricks wide, three courses (the
// middle one with half bricks at the ends), on a fixed base.
BlockProblem brick_wall(double mu) {
  BlockProblem p;
  struct Span {
    double x0, x1;
  };
  const std::vector<std::vector<Span>> courses = {
      {{0, 2}, {2, 4}}, {{0, 1}, {1, 3}, {3, 4}}, {{0, 2}, {2, 4}}};
  std::vector<std::vector<int>> ids(courses.size());
  for (std::size_t c = 0; c < courses.size(); ++c)
    for (const Span& s : courses[c]) {
      const double y0 = static_cast<double>(c), y1 = y0 + 1;
      ids[c].push_back(static_cast<int>(p.blocks.size()));
      p.blocks.push_back(
          polygon({{s.x0, y0}, {s.x1, y0}, {s.x1, y1}, {s.x0, y1}}));
    }
  auto add = [&](int a, int b, Vec2 from, Vec2 to, Vec2 n) {
    p.interfaces.push_back(interface(a, b, from, to, n, mu));
  };
  for (std::size_t c = 0; c < courses.size(); ++c) {
    const double y0 = static_cast<double>(c);
    for (std::size_t i = 0; i < courses[c].size(); ++i) {
      const Span s = courses[c][i];
      if (i > 0)  // head joint with the brick on the left
        add(ids[c][i], ids[c][i - 1], {s.x0, y0}, {s.x0, y0 + 1}, {1, 0});
      if (c == 0) {
        add(ids[c][i], kGroundBody, {s.x0, 0}, {s.x1, 0}, {0, 1});
        continue;
      }
      for (std::size_t j = 0; j < courses[c - 1].size(); ++j) {  // bed joint
        const Span u = courses[c - 1][j];
        const double lo = std::max(s.x0, u.x0), hi = std::min(s.x1, u.x1);
        if (hi > lo) add(ids[c][i], ids[c - 1][j], {lo, y0}, {hi, y0}, {0, 1});
      }
    }
  }
  // A smooth plate on the top course's left end.
  BlockInterface plate;
  plate.a = ids[2][0];
  plate.b = kDrivenBody;
  plate.p = {0, 3};
  plate.q = {0, 2};
  plate.normal = {1, 0};
  plate.friction = 0.0;
  p.interfaces.push_back(plate);
  return p;
}

TEST(Blocks, BrickWallPushedSidewaysSlidesItsTopCourse) {
  const double mu = 0.3, course_weight = 4.0;
  const BlockProblem p = brick_wall(mu);
  double reference = 0.0;
  for (const char* solver : kBackends) {
    const BlockResult r = solve_with(p, solver);
    ASSERT_TRUE(r.ok()) << solver << ": " << r.message;
    EXPECT_NEAR(r.lambda, mu * course_weight, 1e-6 * course_weight) << solver;
    for (std::size_t k = 0; k < p.blocks.size(); ++k) {
      const bool top = k >= 5;
      EXPECT_NEAR(r.motion[k].velocity.x, top ? 1.0 : 0.0, 1e-6) << k;
      EXPECT_NEAR(r.motion[k].velocity.y, top ? mu : 0.0, 1e-6) << k;
      EXPECT_NEAR(r.motion[k].spin, 0.0, 1e-6) << k;
    }
    if (reference == 0.0) reference = r.lambda;
    EXPECT_NEAR(r.lambda, reference, 1e-6 * reference) << solver;
  }
}

TEST(Blocks, ImpossibleSetUpsAreReportedNotCrashed) {
  // A block touching only a smooth plate: nothing carries its weight.
  BlockProblem hanging;
  hanging.blocks.push_back(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  BlockInterface plate;
  plate.a = 0;
  plate.b = kDrivenBody;
  plate.p = {0, 1};
  plate.q = {0, 0};
  plate.normal = {1, 0};
  hanging.interfaces.push_back(plate);
  // A block squeezed between the plate and a fixed smooth wall: the push
  // goes straight into the wall, no interface ever yields.
  BlockProblem squeezed = hanging;
  BlockInterface floor;
  floor.a = 0;
  floor.p = {0, 0};
  floor.q = {1, 0};
  floor.friction = kMu;
  squeezed.interfaces.push_back(floor);
  BlockInterface right;
  right.a = 0;
  right.p = {1, 0};
  right.q = {1, 1};
  right.normal = {-1, 0};
  squeezed.interfaces.push_back(right);
  for (const char* solver : kBackends) {
    const BlockResult a = solve_with(hanging, solver);
    EXPECT_EQ(a.termination, LpTermination::kInfeasible) << solver;
    EXPECT_NE(a.message.find("no equilibrium"), std::string::npos);
    // Ipopt has no unboundedness certificate: it runs into its iteration
    // cap and says so; the simplex and the in-house solver prove it.
    BlockSolveOptions capped;
    capped.solver = solver;
    capped.max_iterations = 200;
    const BlockResult b = solve_blocks(squeezed, capped);
    EXPECT_FALSE(b.ok()) << solver;
    EXPECT_FALSE(b.message.empty()) << solver;
    if (std::string(solver) != "ipopt") {
      EXPECT_EQ(b.termination, LpTermination::kUnbounded) << solver;
      EXPECT_NE(b.message.find("no collapse mechanism"), std::string::npos);
    }
  }
  // Structural problems are refused before any LP.
  BlockProblem floating = squeezed;
  floating.blocks.push_back(polygon({{5, 5}, {6, 5}, {6, 6}}));
  const BlockResult c = solve_blocks(floating);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.message.find("block 1 touches nothing"), std::string::npos);
}

packing::Packing in_situ(int count, std::uint64_t seed, double chamfer) {
  const packing::Rect domain{0, 0, 40, 10};
  packing::SeedOptions so;
  so.kind = packing::SeedKind::kUniform;
  so.count = count;
  so.seed = seed;
  packing::TessellationOptions to;
  to.min_edge = 0.003;
  packing::Packing p =
      packing::tessellate(domain, packing::make_seeds(domain, so), to);
  if (chamfer == 0) return p;
  packing::Packing cut;
  std::string why;
  EXPECT_TRUE(packing::chamfer(p, chamfer, &cut, &why)) << why;
  return cut;
}

// The wall problem of a packing the builder must accept.
BlockProblem wall_problem_of(const packing::Packing& pk,
                             const BlockWallOptions& o, BlockWallGeometry* g) {
  BlockProblem p;
  Invalid why;
  EXPECT_TRUE(block_wall_problem(pk, o, &p, g, &why)) << why;
  return p;
}

TEST(Blocks, VoidFreePackingIsAtLeastAsStrongAsItsChamferedTwin) {
  // 400 cells of 1 m2 in a 40 m x 10 m backfill. Chamfering shortens every
  // contact (less lever arm against rotation) and lightens the blocks; the
  // bulk unit weight in K takes the lighter blocks out, so what is left is
  // the weaker contact set: K_p can only drop.
  for (std::uint64_t seed : {1u, 2u}) {
    BlockWallOptions o;
    o.wall_friction = 0.0;
    BlockWallGeometry g0, g1;
    const BlockProblem full = wall_problem_of(in_situ(400, seed, 0.0), o, &g0);
    const BlockProblem cut = wall_problem_of(in_situ(400, seed, 0.1), o, &g1);
    const BlockResult r0 = solve_blocks(full), r1 = solve_blocks(cut);
    ASSERT_TRUE(r0.ok()) << r0.message;
    ASSERT_TRUE(r1.ok()) << r1.message;
    const double k0 = block_wall_K(r0.lambda, g0),
                 k1 = block_wall_K(r1.lambda, g1);
    EXPECT_GE(k0, k1 * (1 - 1e-6)) << "seed " << seed;
    // A passive wall against frictional blocks: above the at-rest value.
    EXPECT_GT(k1, 1.0);
    EXPECT_EQ(g0.dropped_interfaces, 0);
    EXPECT_LT(g1.bulk_unit_weight, g0.bulk_unit_weight);
    if (seed != 1) continue;
    // Every backend finds the same collapse load on a real packing.
    for (const char* solver : {"glpk", "ipopt"}) {
      const BlockResult r = solve_with(full, solver);
      ASSERT_TRUE(r.ok()) << solver << ": " << r.message;
      EXPECT_NEAR(r.lambda / r0.lambda, 1.0, 1e-6) << solver;
    }
  }
}

TEST(Blocks, WallBuilderPlacesTheWallAboveTheRaiseInConditionB) {
  BlockWallOptions o;
  o.condition = 'B';
  o.raise = 2.5;
  BlockWallGeometry g;
  const BlockProblem p = wall_problem_of(in_situ(400, 1, 0.0), o, &g);
  EXPECT_DOUBLE_EQ(g.retained_height, 7.5);
  int wall = 0, edge = 0;
  for (const BlockInterface& f : p.interfaces) {
    if (f.normal.x != 1.0) continue;
    if (f.b == kDrivenBody) {
      ++wall;
      EXPECT_GE(std::min(f.p.y, f.q.y), 2.5 - 1e-12);
    } else if (f.p.x == 0.0) {
      ++edge;
      EXPECT_LE(std::max(f.p.y, f.q.y), 2.5 + 1e-12);
    }
  }
  EXPECT_EQ(wall, g.wall_contacts);
  EXPECT_GT(wall, 0);
  EXPECT_GT(edge, 0);
  // Active: the least holding force is below the passive collapse load.
  o.mode = WallMode::kActive;
  BlockWallGeometry ga;
  const BlockResult active =
      solve_blocks(wall_problem_of(in_situ(400, 1, 0.0), o, &ga));
  o.mode = WallMode::kPassive;
  const BlockResult passive = solve_blocks(p);
  ASSERT_TRUE(active.ok()) << active.message;
  ASSERT_TRUE(passive.ok()) << passive.message;
  EXPECT_GE(active.lambda, 0.0);
  EXPECT_LT(active.lambda, passive.lambda);
}

}  // namespace
}  // namespace rampart::dlo
