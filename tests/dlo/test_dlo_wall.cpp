// DLO of walls and footings (Smith & Gilbert 2007) against exact and
// bounding solutions. Golden tables list each case with its tolerance and
// source.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rampart/dlo/dlo.hpp"
#include "rampart/dlo/mechanism.hpp"
#include "rampart/dlo/scenes.hpp"

using namespace rampart::dlo;

namespace {

constexpr double kDeg = M_PI / 180.0;
// Backend for these tests; the backends themselves are compared below.
const char* kSolver = "ipm";

double rankine(double phi_deg, WallMode mode) {
  const double s = std::sin(phi_deg * kDeg);
  return mode == WallMode::kPassive ? (1 + s) / (1 - s) : (1 - s) / (1 + s);
}

// Lancellotta (2002), Powrie (2018) eqs 7.2-7.6: a lower bound on the
// normal component of K_p; its active counterpart bounds K_a from above.
double lancellotta(double phi_deg, double delta_deg, WallMode mode) {
  const double phi = phi_deg * kDeg, delta = delta_deg * kDeg;
  const double big = std::asin(std::min(1.0, std::sin(delta) / std::sin(phi)));
  if (mode == WallMode::kPassive)
    return (1 + std::sin(phi) * std::cos(big + delta)) / (1 - std::sin(phi)) *
           std::exp((big + delta) * std::tan(phi));
  return (1 - std::sin(phi) * std::cos(big - delta)) / (1 + std::sin(phi)) *
         std::exp(-(big - delta) * std::tan(phi));
}

struct WallRun {
  DloResult result;
  double K = 0.0;
};

WallRun run_wall(WallOptions w, DloOptions o) {
  rampart::Invalid why;
  EXPECT_TRUE(w.validate(&why)) << why;
  WallRun r;
  r.result = solve_dlo(wall_problem(w), o);
  EXPECT_EQ(r.result.termination, LpTermination::kOptimal) << r.result.message;
  const double force = w.mode == WallMode::kPassive ? r.result.block_force
                                                    : -r.result.block_force;
  r.K = 2 * force / (w.soil.unit_weight * w.height * w.height);
  return r;
}

WallOptions wall(double phi, double delta, WallMode mode, double width_ratio) {
  WallOptions w;
  w.height = 1.0;
  w.width = width_ratio;
  w.condition = 'A';
  w.mode = mode;
  w.soil = {phi, 0.0, 1.0};
  w.wall_friction_deg = delta;
  return w;
}

DloOptions options(int nodes) {
  DloOptions o;
  o.nodes = nodes;
  o.solver = kSolver;
  return o;
}

}  // namespace

// Smooth wall: Rankine is exact (its stress field is admissible and its
// planar wedge is a mechanism), so the DLO must reproduce it; 0.1 % is the
// issue's tolerance, reached by lines close to the wedge angle.
TEST(DloWall, SmoothWallGivesRankine) {
  for (double phi : {20.0, 30.0, 40.0}) {
    for (WallMode mode : {WallMode::kPassive, WallMode::kActive}) {
      const WallRun r =
          run_wall(wall(phi, 0.0, mode, mode == WallMode::kPassive ? 3.0 : 1.0),
                   options(300));
      const double k = rankine(phi, mode);
      EXPECT_NEAR(r.K / k, 1.0, 1e-3)
          << "phi " << phi
          << (mode == WallMode::kPassive ? " passive" : " active");
      // Upper-bound method: never below the exact passive value, never
      // above the exact active one.
      if (mode == WallMode::kPassive)
        EXPECT_GE(r.K, k * (1 - 1e-9));
      else
        EXPECT_LE(r.K, k * (1 + 1e-9));
    }
  }
}

// Rough walls: the DLO value bounds the truth from the kinematic side, the
// Lancellotta value from the static side (Lancellotta 2002).
TEST(DloWall, RoughWallsRespectTheLancellottaBounds) {
  for (double ratio : {1.0 / 3.0, 2.0 / 3.0, 1.0}) {
    const double phi = 30.0, delta = ratio * phi;
    const WallRun p =
        run_wall(wall(phi, delta, WallMode::kPassive, 3.0), options(300));
    EXPECT_GE(p.K, lancellotta(phi, delta, WallMode::kPassive))
        << "delta/phi " << ratio;
    const WallRun a =
        run_wall(wall(phi, delta, WallMode::kActive, 1.5), options(300));
    EXPECT_LE(a.K, lancellotta(phi, delta, WallMode::kActive))
        << "delta/phi " << ratio;
    EXPECT_GT(a.K, 0.0);
  }
}

// Nested lattices: every line of the coarse layout is a union of lines of
// the fine one, so the fine optimum can only be lower.
TEST(DloWall, RefiningANestedGridNeverRaisesKp) {
  double last = INFINITY;
  for (double h : {1.0 / 3.0, 1.0 / 6.0, 1.0 / 12.0}) {
    DloOptions o = options(0);
    o.nodes = 4;
    o.spacing = h;
    const WallRun r = run_wall(wall(30.0, 20.0, WallMode::kPassive, 3.0), o);
    EXPECT_LE(r.K, last * (1 + 1e-9)) << "spacing " << h;
    last = r.K;
  }
}

// Smooth wall with cohesion: Bell's exact passive force
// P = K_p gamma H^2 / 2 + 2 c sqrt(K_p) H.
TEST(DloWall, CohesiveSmoothWallGivesBell) {
  WallOptions w = wall(25.0, 0.0, WallMode::kPassive, 3.0);
  w.soil.cohesion = 0.2;
  w.wall_adhesion = 0.0;
  const WallRun r = run_wall(w, options(300));
  const double kp = rankine(25.0, WallMode::kPassive);
  const double bell = 0.5 * kp + 2 * 0.2 * std::sqrt(kp);
  EXPECT_NEAR(r.result.block_force / bell, 1.0, 1e-3);
}

// Smooth wall under a uniform surcharge q: Rankine gives
// P = K (gamma H^2 / 2 + q H), passive and active.
TEST(DloWall, SurchargeAddsRankineThrust) {
  for (WallMode mode : {WallMode::kPassive, WallMode::kActive}) {
    WallOptions w =
        wall(30.0, 0.0, mode, mode == WallMode::kPassive ? 3.0 : 1.0);
    w.surcharge = 0.5;
    const WallRun r = run_wall(w, options(300));
    const double force = mode == WallMode::kPassive ? r.result.block_force
                                                    : -r.result.block_force;
    const double exact = rankine(30.0, mode) * (0.5 + 0.5);
    EXPECT_NEAR(force / exact, 1.0, 1e-3)
        << (mode == WallMode::kPassive ? "passive" : "active");
  }
}

// Prandtl: a rigid strip footing on weightless cohesive soil, N_c = 2 + pi,
// rough or smooth; 1 % is the tolerance.
TEST(DloFooting, PrandtlBearingCapacity) {
  for (bool rough : {true, false}) {
    FootingOptions f;
    f.breadth = 2.0;
    f.depth = 1.5;
    f.extent = 2.5;
    f.rough = rough;
    DloOptions o = options(300);
    const DloResult r = solve_dlo(footing_problem(f), o);
    ASSERT_EQ(r.termination, LpTermination::kOptimal) << r.message;
    const double nc = 2 * r.block_force / (f.soil.cohesion * f.breadth);
    EXPECT_NEAR(nc / (2 + M_PI), 1.0, 0.01) << (rough ? "rough" : "smooth");
    EXPECT_GE(nc, (2 + M_PI) * (1 - 1e-9));  // an upper bound
  }
}

// Member adding prices every left-out line with the duals, so it must end
// at the full LP's optimum.
TEST(DloWall, AdaptiveEqualsFull) {
  for (double delta : {0.0, 30.0}) {
    DloOptions full = options(200);
    full.adaptive = false;
    DloOptions adaptive = options(200);
    const WallRun f =
        run_wall(wall(30.0, delta, WallMode::kPassive, 3.0), full);
    const WallRun a =
        run_wall(wall(30.0, delta, WallMode::kPassive, 3.0), adaptive);
    EXPECT_NEAR(a.K / f.K, 1.0, 1e-6) << "delta " << delta;
    EXPECT_LT(a.result.lp_discontinuities, f.result.lp_discontinuities);
    EXPECT_EQ(f.result.lp_discontinuities, f.result.potential_discontinuities);
  }
}

// K does not depend on the unit weight (cohesionless soil): the LP costs
// scale with gamma and nothing else does.
TEST(DloWall, UnitWeightScalesOutExactly) {
  WallOptions w = wall(30.0, 15.0, WallMode::kPassive, 3.0);
  w.soil.unit_weight = 1e-3;
  const double k_small = run_wall(w, options(150)).K;
  w.soil.unit_weight = 1e6;
  const double k_large = run_wall(w, options(150)).K;
  EXPECT_NEAR(k_small / k_large, 1.0, 1e-7);
}

// Extremes: each ends with a finite K inside its bounds.
TEST(DloWall, ExtremesStayFiniteAndBounded) {
  struct Case {
    double phi, delta;
    WallMode mode;
    int nodes;
  };
  const Case cases[] = {
      {1.0, 0.0, WallMode::kPassive, 200},  {1.0, 1.0, WallMode::kActive, 200},
      {50.0, 0.0, WallMode::kPassive, 200},

      {50.0, 50.0, WallMode::kActive, 200}, {30.0, 0.0, WallMode::kPassive, 4},
      {30.0, 30.0, WallMode::kActive, 4}};
  for (const Case& c : cases) {
    const WallRun r = run_wall(
        wall(c.phi, c.delta, c.mode, c.mode == WallMode::kPassive ? 3.0 : 1.5),
        options(c.nodes));
    ASSERT_TRUE(std::isfinite(r.K));
    if (c.mode == WallMode::kPassive)
      EXPECT_GE(r.K, lancellotta(c.phi, c.delta, c.mode) * (1 - 1e-9));
    else
      EXPECT_LE(r.K, lancellotta(c.phi, c.delta, c.mode) * (1 + 1e-9));
    EXPECT_GT(r.K, 0.0);
  }
}

// With associated flow every jump at the toe of a condition-A wall points
// within the arc [min(phi, phi_b), 270 - min(delta, phi)] deg; the wall's
// unit translation lies outside it once delta + phi_b > 90 deg, so no
// mechanism exists (K_p unbounded). That must be reported, not solved.
// Condition B, or a smoother base, unlocks it.
TEST(DloWall, LockedToeIsReportedInfeasible) {
  WallOptions w = wall(50.0, 50.0, WallMode::kPassive, 3.0);
  const DloResult locked = solve_dlo(wall_problem(w), options(200));
  EXPECT_EQ(locked.termination, LpTermination::kInfeasible);
  EXPECT_NE(locked.message.find("no mechanism"), std::string::npos)
      << locked.message;
  w.base_friction_deg = 30.0;
  EXPECT_GE(run_wall(w, options(200)).K,
            lancellotta(50.0, 50.0, WallMode::kPassive));
  w.base_friction_deg = -1;
  w.condition = 'B';
  w.raise = 0.25;
  EXPECT_GE(run_wall(w, options(200)).K,
            lancellotta(50.0, 50.0, WallMode::kPassive));
}

TEST(DloWall, ConditionBHasSoilUnderTheWall) {
  WallOptions w = wall(30.0, 0.0, WallMode::kPassive, 3.0);
  w.condition = 'B';
  w.raise = 0.25;
  const WallRun b = run_wall(w, options(300));
  // Soil below the toe adds resistance the wall must overcome or drag:
  // never less than the Rankine value on the retained height.
  EXPECT_GE(b.K, rankine(30.0, WallMode::kPassive) * (1 - 1e-9));
  EXPECT_TRUE(std::isfinite(b.K));
}

TEST(DloWall, InvalidInputNamesTheField) {
  rampart::Invalid why;
  EXPECT_FALSE(wall(30.0, 31.0, WallMode::kPassive, 3).validate(&why));
  EXPECT_NE(why.message().find("delta"), std::string::npos);
  EXPECT_FALSE(wall(90.0, 0.0, WallMode::kPassive, 3).validate(&why));
  EXPECT_NE(why.message().find("phi"), std::string::npos);
  WallOptions w = wall(30.0, 0.0, WallMode::kPassive, 3);
  w.height = 0;
  EXPECT_FALSE(w.validate(&why));
  EXPECT_NE(why.message().find("height"), std::string::npos);
  DloOptions o;
  o.nodes = 3;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("nodes"), std::string::npos);
  o.nodes = 100;
  o.solver = "cplex";
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("solver"), std::string::npos);
}

// Refused options or a refused problem come back as a refused call naming
// the field, not as a numerical failure of the LP.
TEST(DloWall, RefusedInputIsACallStatusNotATermination) {
  DloOptions o;
  o.nodes = 3;
  const Problem p = wall_problem(wall(30.0, 0.0, WallMode::kPassive, 3));
  DloResult r = solve_dlo(p, o);
  EXPECT_EQ(r.call, LpCall::kInvalidOptions);
  EXPECT_EQ(r.invalid.field, "nodes");
  Problem bad = p;
  bad.soil.friction_deg = 95.0;
  r = solve_dlo(bad, DloOptions{});
  EXPECT_EQ(r.call, LpCall::kInvalidProblem);
  EXPECT_EQ(r.invalid.field, "phi");
}

// A domain too slender for a lattice is refused before anything is
// allocated, naming the node count: 1e8 m by 1 m at 2000 nodes would be a
// lattice of 447 215 x 2 points (the spacing sqrt(1e8 / 2000) = 224 m
// gives one row of cells), and at 1e20 m the height is below the
// coordinate tolerance of the width. 1e6 m by 1 m still lays out (89 444
// points, two rows).
TEST(DloWall, ASlenderDomainIsRefusedBeforeItsLatticeIsBuilt) {
  for (double width : {1e8, 1e20}) {
    WallOptions w = wall(30.0, 0.0, WallMode::kPassive, 1);
    w.width = width;
    DloOptions o;
    o.nodes = 2000;
    const DloResult r = solve_dlo(wall_problem(w), o);
    EXPECT_EQ(r.call, LpCall::kInvalidProblem) << width;
    EXPECT_EQ(r.invalid.field, "nodes") << width;
  }
  WallOptions w = wall(30.0, 0.0, WallMode::kPassive, 1);
  w.width = 1e6;
  NodeLayout layout;
  rampart::Invalid why;
  ASSERT_TRUE(make_node_layout(wall_problem(w), 2000, &layout, &why))
      << why.message();
  EXPECT_EQ(layout.position.size(), 89444u);
}

// The velocity field recovered from the jumps: a smooth passive wall
// pushes the Rankine wedge along at the wall's horizontal speed, lifting
// it; soil beyond the wedge stays at rest.
TEST(DloMechanism, RankineWedgeVelocities) {
  const WallOptions w = wall(30.0, 0.0, WallMode::kPassive, 3.0);
  const Problem p = wall_problem(w);
  const DloResult r = solve_dlo(p, options(300));
  ASSERT_EQ(r.termination, LpTermination::kOptimal);
  const Vec2 in_wedge = velocity_at(p, r.mechanism, {0.2, 0.8});
  EXPECT_NEAR(in_wedge.x, 1.0, 1e-6);
  EXPECT_GT(in_wedge.y, 0.1);
  const Vec2 outside = velocity_at(p, r.mechanism, {2.9, 0.2});
  EXPECT_NEAR(outside.x, 0.0, 1e-9);
  EXPECT_NEAR(outside.y, 0.0, 1e-9);
}

// The three backends solve the same DLO LPs to the same optimum (1e-6,
// the tolerance), passive and active, smooth and rough.
TEST(DloBackends, AgreeOnWallProblems) {
  for (double delta : {0.0, 20.0}) {
    for (WallMode mode : {WallMode::kPassive, WallMode::kActive}) {
      double reference = 0.0;
      for (const char* solver : {"ipm", "glpk", "ipopt"}) {
        DloOptions o = options(150);
        o.solver = solver;
        const WallRun r = run_wall(
            wall(30.0, delta, mode, mode == WallMode::kPassive ? 3.0 : 1.0), o);
        if (reference == 0.0) reference = r.K;
        EXPECT_NEAR(r.K / reference, 1.0, 1e-6) << solver << " delta " << delta;
      }
    }
  }
}
