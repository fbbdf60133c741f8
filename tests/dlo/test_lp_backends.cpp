// The GLPK and Ipopt LP backends against the golden table: termination,
// objective, primal and dual feasibility in the interface's sign
// convention (A^T y + z = c, z >= 0), strong duality; agreement between
// the backends; GLPK's warm start after appending columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "lp_golden.hpp"
#include "rampart/dlo/lp.hpp"

namespace rampart::dlo {
namespace {

using testing::golden_lps;
using testing::GoldenLp;

const std::vector<GoldenLp>& table() {
  static const std::vector<GoldenLp> t = golden_lps();
  return t;
}

double inf_norm(const std::vector<double>& v) {
  double r = 0.0;
  for (double e : v) r = std::max(r, std::abs(e));
  return r;
}

// Ipopt solves the 1000x5000 random LP correctly (objective error 8e-9)
// but takes about 6 s (19 iterations, MUMPS factorisations dominate
// whatever mumps_pivot_order) on the 2-core reference machine, more than
// this file's budget, so that size is left to GLPK for Ipopt only.
bool too_large_for(const std::string& backend, const GoldenLp& g) {
  return backend == "ipopt" && g.model.columns() > 2000;
}

struct Residuals {
  double primal = 0.0;  // ||Ax - b||_inf / max(1, ||b||_inf)
  double dual = 0.0;    // ||A^T y + z - c||_inf / max(1, ||c||_inf)
  double gap = 0.0;     // |c^T x - b^T y| / max(1, |c^T x|)
  double min_x = 0.0;   // smallest x_j on non-negative columns
  double min_z = 0.0;   // smallest z_j on non-negative columns
};

Residuals residuals(const LpModel& m, const LpSolution& s) {
  Residuals r;
  std::vector<double> ax(m.rows, 0.0);
  double ctx = 0.0;
  double dual = 0.0;
  for (int j = 0; j < m.columns(); ++j) {
    double aty = 0.0;
    for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k) {
      ax[m.row_index[k]] += m.value[k] * s.x[j];
      aty += m.value[k] * s.y[m.row_index[k]];
    }
    ctx += m.cost[j] * s.x[j];
    dual = std::max(dual, std::abs(aty + s.z[j] - m.cost[j]));
    if (!m.free[j]) {
      r.min_x = std::min(r.min_x, s.x[j]);
      r.min_z = std::min(r.min_z, s.z[j]);
    } else {
      EXPECT_EQ(s.z[j], 0.0) << "free column " << j;
    }
  }
  double bty = 0.0;
  for (int i = 0; i < m.rows; ++i) {
    ax[i] -= m.rhs[i];
    bty += m.rhs[i] * s.y[i];
  }
  r.primal = inf_norm(ax) / std::max(1.0, inf_norm(m.rhs));
  r.dual = dual / std::max(1.0, inf_norm(m.cost));
  r.gap = std::abs(ctx - bty) / std::max(1.0, std::abs(ctx));
  return r;
}

void check_golden(const std::string& backend) {
  for (const GoldenLp& g : table()) {
    SCOPED_TRACE(backend + " on " + g.name);
    if (too_large_for(backend, g)) continue;
    auto solver = make_lp_solver(backend);
    ASSERT_NE(solver, nullptr);
    const LpSolution s = solver->solve(g.model, LpOptions{});
    ASSERT_EQ(s.termination, g.expected)
        << termination_name(s.termination) << " vs "
        << termination_name(g.expected) << ": " << s.message;
    EXPECT_FALSE(s.message.empty());
    if (g.expected != LpTermination::kOptimal) {
      std::printf("  %-6s %-16s %s (%s)  %5d it  %.3f s\n", backend.c_str(),
                  g.name.c_str(), termination_name(s.termination),
                  s.message.c_str(), s.iterations, s.seconds);
      continue;
    }
    ASSERT_EQ(s.x.size(), static_cast<std::size_t>(g.model.columns()));
    ASSERT_EQ(s.z.size(), static_cast<std::size_t>(g.model.columns()));
    ASSERT_EQ(s.y.size(), static_cast<std::size_t>(g.model.rows));
    const double scale = std::max(1.0, std::abs(g.objective));
    EXPECT_LE(std::abs(s.objective - g.objective) / scale, g.tolerance)
        << "objective " << s.objective << " expected " << g.objective;
    const Residuals r = residuals(g.model, s);
    EXPECT_LE(r.primal, 1e-7);
    EXPECT_GE(r.min_x, -1e-9);
    EXPECT_LE(r.dual, 1e-7);
    EXPECT_GE(r.min_z, -1e-7);
    EXPECT_LE(r.gap, 1e-7);
    std::printf(
        "  %-6s %-16s obj err %.1e  primal %.1e  dual %.1e  gap %.1e  %5d it  "
        "%.3f s\n",
        backend.c_str(), g.name.c_str(),
        std::abs(s.objective - g.objective) / scale, r.primal, r.dual, r.gap,
        s.iterations, s.seconds);
  }
}

TEST(GlpkBackend, GoldenTable) { check_golden("glpk"); }

TEST(IpoptBackend, GoldenTable) { check_golden("ipopt"); }

TEST(LpBackends, AgreeOnEveryOptimalGoldenLp) {
  auto glpk = make_lp_solver("glpk");
  auto ipopt = make_lp_solver("ipopt");
  for (const GoldenLp& g : table()) {
    if (g.expected != LpTermination::kOptimal || too_large_for("ipopt", g))
      continue;
    SCOPED_TRACE(g.name);
    const LpSolution a = glpk->solve(g.model, LpOptions{});
    const LpSolution b = ipopt->solve(g.model, LpOptions{});
    ASSERT_EQ(a.termination, LpTermination::kOptimal) << a.message;
    ASSERT_EQ(b.termination, LpTermination::kOptimal) << b.message;
    EXPECT_LE(std::abs(a.objective - b.objective) /
                  std::max(1.0, std::abs(a.objective)),
              1e-6);
  }
}

// Pins the sign convention on the hand LP: both inequalities are tight at
// x = (1.6, 1.2), so B^T y = c_B gives y = (-0.4, -0.2) and the slacks'
// reduced costs are z = -y.
TEST(LpBackends, DualSignsOnTheHandLp) {
  const GoldenLp& g = table()[0];
  for (const char* backend : {"glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    const LpSolution s = make_lp_solver(backend)->solve(g.model, LpOptions{});
    ASSERT_EQ(s.termination, LpTermination::kOptimal) << s.message;
    EXPECT_NEAR(s.y[0], -0.4, 1e-8);
    EXPECT_NEAR(s.y[1], -0.2, 1e-8);
    EXPECT_NEAR(s.z[0], 0.0, 1e-8);
    EXPECT_NEAR(s.z[1], 0.0, 1e-8);
    EXPECT_NEAR(s.z[2], 0.4, 1e-8);
    EXPECT_NEAR(s.z[3], 0.2, 1e-8);
  }
}

TEST(LpBackends, UnknownNameGivesNull) {
  EXPECT_EQ(make_lp_solver("nope"), nullptr);
}

TEST(LpBackends, MalformedModelIsReportedNotFatal) {
  LpModel m(2);
  m.rhs = {1, 1};
  m.add_column(1, {{0, 1}});
  m.add_column(1, {{2, 1}});  // row 2 of a 2-row model
  for (const char* backend : {"glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    auto solver = make_lp_solver(backend);
    const LpSolution s = solver->solve(m, LpOptions{});
    EXPECT_EQ(s.termination, LpTermination::kNumericalFailure);
    EXPECT_NE(s.message.find("outside"), std::string::npos) << s.message;
  }
}

// An invalid model is the caller's error, told apart from the model's
// status: every backend refuses the call instead of reporting a solve.
TEST(LpBackends, InvalidModelIsARefusedCallNotASolveStatus) {
  LpModel m(2);
  m.rhs = {1, 1};
  m.add_column(1, {{0, 1}});
  m.add_column(1, {{2, 1}});  // row 2 of a 2-row model
  for (const char* backend : {"ipm", "glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    const LpSolution s = make_lp_solver(backend)->solve(m, LpOptions{});
    EXPECT_TRUE(s.refused());
    EXPECT_EQ(s.call, LpCall::kInvalidModel);
    EXPECT_EQ(s.invalid.field, "entry 1");
  }
  // A valid model is a proper call, whatever its status.
  LpModel infeasible(1);
  infeasible.rhs = {1};
  infeasible.add_column(1, {{0, -1}});
  for (const char* backend : {"ipm", "glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    const LpSolution s =
        make_lp_solver(backend)->solve(infeasible, LpOptions{});
    EXPECT_EQ(s.call, LpCall::kSolved);
    EXPECT_FALSE(s.refused());
  }
}

// LpModel does not forbid repeated rows within a column; GLPK would abort
// on them, so the backend sums them as Ipopt's triplets do.
TEST(LpBackends, RepeatedRowEntriesAreSummed) {
  LpModel repeated(1), merged(1);
  repeated.rhs = merged.rhs = {4};
  repeated.add_column(-1, {{0, 1}, {0, 1}});
  merged.add_column(-1, {{0, 2}});
  repeated.add_column(0, {{0, 1}});
  merged.add_column(0, {{0, 1}});
  for (const char* backend : {"glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    const LpSolution a = make_lp_solver(backend)->solve(repeated, LpOptions{});
    const LpSolution b = make_lp_solver(backend)->solve(merged, LpOptions{});
    ASSERT_EQ(a.termination, LpTermination::kOptimal) << a.message;
    EXPECT_NEAR(a.objective, -2.0, 1e-8);
    EXPECT_NEAR(a.objective, b.objective, 1e-8);
  }
}

TEST(LpBackends, ModelWithoutColumns) {
  LpModel zero(2), nonzero(2);
  nonzero.rhs = {0, 1};
  for (const char* backend : {"glpk", "ipopt"}) {
    SCOPED_TRACE(backend);
    EXPECT_EQ(make_lp_solver(backend)->solve(zero, LpOptions{}).termination,
              LpTermination::kOptimal);
    EXPECT_EQ(make_lp_solver(backend)->solve(nonzero, LpOptions{}).termination,
              LpTermination::kInfeasible);
  }
}

// The first `columns` columns of a model, as a model of its own.
LpModel leading_columns(const LpModel& full, int columns) {
  LpModel m(full.rows);
  m.rhs = full.rhs;
  for (int j = 0; j < columns; ++j) {
    std::vector<std::pair<int, double>> entries;
    for (int k = full.column_start[j]; k < full.column_start[j + 1]; ++k)
      entries.push_back({full.row_index[k], full.value[k]});
    m.add_column(full.cost[j], entries, full.free[j] != 0);
  }
  return m;
}

TEST(GlpkBackend, WarmStartAfterAppendingColumns) {
  for (const GoldenLp& g : table()) {
    if (g.name.rfind("random", 0) != 0) continue;
    SCOPED_TRACE(g.name);
    const LpModel half = leading_columns(g.model, g.model.columns() / 2);

    auto cold = make_lp_solver("glpk");
    const LpSolution c = cold->solve(g.model, LpOptions{});
    ASSERT_EQ(c.termination, LpTermination::kOptimal) << c.message;

    auto warm = make_lp_solver("glpk");
    const LpSolution h = warm->solve(half, LpOptions{});
    const LpSolution w = warm->solve(g.model, LpOptions{});
    ASSERT_EQ(w.termination, LpTermination::kOptimal) << w.message;
    EXPECT_LE(std::abs(w.objective - c.objective) /
                  std::max(1.0, std::abs(c.objective)),
              1e-9);
    EXPECT_LT(w.iterations, c.iterations);
    const Residuals r = residuals(g.model, w);
    EXPECT_LE(r.primal, 1e-7);
    EXPECT_LE(r.dual, 1e-7);
    std::printf(
        "  warm %-16s half: %s %d it; full warm %d it vs cold %d it (%.3f s vs "
        "%.3f s)\n",
        g.name.c_str(), termination_name(h.termination), h.iterations,
        w.iterations, c.iterations, w.seconds, c.seconds);

    // Re-solving the unchanged model from the optimal basis needs no pivots.
    const LpSolution again = warm->solve(g.model, LpOptions{});
    EXPECT_EQ(again.termination, LpTermination::kOptimal);
    EXPECT_EQ(again.iterations, 0);
  }
}

TEST(GlpkBackend, ChangedRowsRebuildInsteadOfWarmStarting) {
  const GoldenLp& g = table()[0];
  auto solver = make_lp_solver("glpk");
  ASSERT_EQ(solver->solve(g.model, LpOptions{}).termination,
            LpTermination::kOptimal);
  LpModel other = g.model;
  other.rhs = {2, 6};  // now x = (2, 0) is optimal, objective -2
  const LpSolution s = solver->solve(other, LpOptions{});
  ASSERT_EQ(s.termination, LpTermination::kOptimal) << s.message;
  EXPECT_NEAR(s.objective, -2.0, 1e-12);
  EXPECT_NEAR(s.x[0], 2.0, 1e-12);
}

TEST(GlpkBackend, IterationLimitIsReported) {
  const GoldenLp& g = table()[6];  // random 200x600
  LpOptions o;
  o.max_iterations = 3;
  const LpSolution s = make_lp_solver("glpk")->solve(g.model, o);
  EXPECT_EQ(s.termination, LpTermination::kIterationLimit) << s.message;
}

TEST(IpoptBackend, IterationLimitIsReported) {
  const GoldenLp& g = table()[6];
  LpOptions o;
  o.max_iterations = 3;
  const LpSolution s = make_lp_solver("ipopt")->solve(g.model, o);
  EXPECT_EQ(s.termination, LpTermination::kIterationLimit) << s.message;
  EXPECT_EQ(s.iterations, 3);
}

}  // namespace
}  // namespace rampart::dlo

// A time limit stops every backend with kIterationLimit instead of
// running on (the benchmark cuts the slow full simplex this way).
TEST(LpBackends, TimeLimitIsReported) {
  const rampart::dlo::testing::GoldenLp g =
      rampart::dlo::testing::random_lp_with_known_optimum(1000, 5000, 0.003, 3,
                                                          20);
  for (const char* name : {"ipm", "glpk", "ipopt"}) {
    auto solver = rampart::dlo::make_lp_solver(name);
    rampart::dlo::LpOptions o;
    o.time_limit = 1e-3;
    const rampart::dlo::LpSolution s = solver->solve(g.model, o);
    EXPECT_EQ(s.termination, rampart::dlo::LpTermination::kIterationLimit)
        << name << ": " << s.message;
  }
}
