// Tests of the in-house interior-point LP solver ("ipm"): the golden table,
// then problems built so their answer is known by construction (dense
// columns, rank deficiency, extreme scaling, infeasible and unbounded
// variants of random LPs) and malformed input.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "lp_golden.hpp"
#include "rampart/dlo/lp.hpp"

namespace rampart::dlo {
namespace {

using testing::golden_lps;
using testing::GoldenLp;
using testing::random_lp_with_known_optimum;
using Column = std::vector<std::pair<int, double>>;

LpSolution solve(const LpModel& model, LpOptions options = {}) {
  auto solver = make_lp_solver("ipm");
  EXPECT_NE(solver, nullptr);
  return solver->solve(model, options);
}

double inf_norm(const std::vector<double>& v) {
  double s = 0.0;
  for (double a : v) s = std::max(s, std::abs(a));
  return s;
}

std::vector<double> times(const LpModel& m, const std::vector<double>& x) {
  std::vector<double> ax(static_cast<std::size_t>(m.rows), 0.0);
  for (int j = 0; j < m.columns(); ++j)
    for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k)
      ax[m.row_index[k]] += m.value[k] * x[j];
  return ax;
}

std::vector<double> transpose_times(const LpModel& m,
                                    const std::vector<double>& y) {
  std::vector<double> aty(static_cast<std::size_t>(m.columns()), 0.0);
  for (int j = 0; j < m.columns(); ++j)
    for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k)
      aty[j] += m.value[k] * y[m.row_index[k]];
  return aty;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Optimality to the test's tolerances: primal and dual feasibility relative
// to the data's scale, signs, and the duality gap.
void expect_optimal(const LpModel& m, const LpSolution& s, double objective,
                    double obj_tol, double obj_scale) {
  ASSERT_EQ(s.termination, LpTermination::kOptimal) << s.message;
  ASSERT_EQ(s.x.size(), static_cast<std::size_t>(m.columns()));
  ASSERT_EQ(s.y.size(), static_cast<std::size_t>(m.rows));
  ASSERT_EQ(s.z.size(), static_cast<std::size_t>(m.columns()));
  EXPECT_NEAR(s.objective, objective, obj_tol * obj_scale) << s.message;
  const double b_norm = inf_norm(m.rhs), c_norm = inf_norm(m.cost);
  const std::vector<double> ax = times(m, s.x), aty = transpose_times(m, s.y);
  double primal = 0.0, dual = 0.0;
  for (int i = 0; i < m.rows; ++i)
    primal = std::max(primal, std::abs(ax[i] - m.rhs[i]));
  for (int j = 0; j < m.columns(); ++j) {
    dual = std::max(dual, std::abs(aty[j] + s.z[j] - m.cost[j]));
    if (m.free[j]) {
      EXPECT_EQ(s.z[j], 0.0) << "column " << j;
    } else {
      EXPECT_GE(s.x[j], -1e-9 * std::max(1.0, inf_norm(s.x))) << "column " << j;
      EXPECT_GE(s.z[j], -1e-7 * std::max(1.0, c_norm)) << "column " << j;
    }
  }
  EXPECT_LE(primal, 1e-7 * std::max(1.0, b_norm));
  EXPECT_LE(dual, 1e-7 * std::max(1.0, c_norm));
  const double cx = dot(m.cost, s.x), by = dot(m.rhs, s.y);
  EXPECT_LE(std::abs(cx - by), 1e-7 * std::max(1.0, std::abs(cx)));
  EXPECT_NEAR(s.objective, cx, 1e-9 * std::max(1.0, std::abs(cx)));
}

// y with b^T y > 0 and A^T y <= 0 (= 0 on free columns), to tolerance.
void expect_infeasibility_certificate(const LpModel& m, const LpSolution& s) {
  ASSERT_EQ(s.termination, LpTermination::kInfeasible) << s.message;
  ASSERT_EQ(s.y.size(), static_cast<std::size_t>(m.rows));
  const double by = dot(m.rhs, s.y);
  ASSERT_GT(by, 0.0);
  const std::vector<double> aty = transpose_times(m, s.y);
  const double scale = 1e-6 * by;
  for (int j = 0; j < m.columns(); ++j)
    EXPECT_LE(m.free[j] ? std::abs(aty[j]) : aty[j], scale) << "column " << j;
}

// d >= 0 (free entries any) with A d = 0 and c^T d < 0, to tolerance.
void expect_unboundedness_certificate(const LpModel& m, const LpSolution& s) {
  ASSERT_EQ(s.termination, LpTermination::kUnbounded) << s.message;
  ASSERT_EQ(s.x.size(), static_cast<std::size_t>(m.columns()));
  const double cd = dot(m.cost, s.x);
  ASSERT_LT(cd, 0.0);
  for (int j = 0; j < m.columns(); ++j)
    if (!m.free[j]) {
      EXPECT_GE(s.x[j], 0.0);
    }
  EXPECT_LE(inf_norm(times(m, s.x)), 1e-6 * -cd);
}

std::vector<Column> columns_of(const LpModel& m) {
  std::vector<Column> cols(static_cast<std::size_t>(m.columns()));
  for (int j = 0; j < m.columns(); ++j)
    for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k)
      cols[j].push_back({m.row_index[k], m.value[k]});
  return cols;
}

LpModel rebuild(int rows, const std::vector<double>& rhs,
                const std::vector<Column>& cols,
                const std::vector<double>& cost,
                const std::vector<char>& is_free) {
  LpModel m(rows);
  m.rhs = rhs;
  for (std::size_t j = 0; j < cols.size(); ++j)
    m.add_column(cost[j], cols[j], is_free[j] != 0);
  return m;
}

// An LP over the given columns whose optimum is known: as in
// random_lp_with_known_optimum, complementary x*, z* >= 0 and any y* fix b
// and c. Columns listed in basic get x* > 0.
GoldenLp constructed_lp(int rows, const std::vector<Column>& cols,
                        std::uint64_t seed, const std::vector<int>& basic) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(static_cast<std::size_t>(rows));
  for (double& v : y) v = 2 * u(rng) - 1;
  GoldenLp g;
  g.model = LpModel(rows);
  g.objective = 0.0;
  std::vector<double> b(static_cast<std::size_t>(rows), 0.0);
  for (std::size_t j = 0; j < cols.size(); ++j) {
    const bool is_basic =
        u(rng) < 0.4 || std::count(basic.begin(), basic.end(), j) > 0;
    const double x = is_basic ? 0.5 + u(rng) : 0.0;
    double c = is_basic ? 0.0 : 0.1 + u(rng);
    for (const auto& [i, a] : cols[j]) {
      b[i] += a * x;
      c += a * y[i];
    }
    g.objective += c * x;
    g.model.add_column(c, cols[j]);
  }
  g.model.rhs = b;
  g.expected = LpTermination::kOptimal;
  g.tolerance = 1e-7;
  return g;
}

TEST(InteriorPoint, GoldenTable) {
  for (const GoldenLp& g : golden_lps()) {
    SCOPED_TRACE(g.name);
    const LpSolution s = solve(g.model);
    std::printf("  %-22s %-12s %3d iterations  %.3f s  %s\n", g.name.c_str(),
                termination_name(s.termination), s.iterations, s.seconds,
                s.message.c_str());
    ASSERT_EQ(s.termination, g.expected) << s.message;
    if (g.expected == LpTermination::kOptimal)
      expect_optimal(g.model, s, g.objective, g.tolerance,
                     std::max(1.0, std::abs(g.objective)));
    else if (g.expected == LpTermination::kInfeasible)
      expect_infeasibility_certificate(g.model, s);
    else if (g.expected == LpTermination::kUnbounded)
      expect_unboundedness_certificate(g.model, s);
  }
}

TEST(InteriorPoint, LargeRandomLp) {
  // Timing is reported, not asserted (docs/architecture.md, conventions:
  // benchmarks apart from tests).
  const GoldenLp g = random_lp_with_known_optimum(3000, 20000, 0.0001, 7, 50);
  const LpSolution s = solve(g.model);
  std::printf("  3000 x 20000 (%zu nonzeros): %d iterations, %.2f s, %s\n",
              g.model.value.size(), s.iterations, s.seconds, s.message.c_str());
  expect_optimal(g.model, s, g.objective, g.tolerance,
                 std::max(1.0, std::abs(g.objective)));
}

TEST(InteriorPoint, ManyFreeColumns) {
  const GoldenLp g = random_lp_with_known_optimum(300, 900, 0.01, 11, 150);
  const LpSolution s = solve(g.model);
  expect_optimal(g.model, s, g.objective, g.tolerance,
                 std::max(1.0, std::abs(g.objective)));
}

TEST(InteriorPoint, DenseColumn) {
  const int rows = 400, cols = 1200;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Column> columns(cols);
  for (int j = 0; j < cols; ++j) {
    columns[j].push_back({j % rows, 1.0 + u(rng)});
    for (int i = 0; i < rows; ++i)
      if (i != j % rows && u(rng) < 0.005)
        columns[j].push_back({i, 2 * u(rng) - 1});
  }
  // Two dense columns, one of them in the optimal basis. Rows 0..9 are
  // reached otherwise only by one singleton column each, so once those
  // are nonbasic the factor without the dense columns is nearly singular
  // there and the low-rank correction carries those rows.
  for (int d = 0; d < 2; ++d) {
    Column dense;
    for (int i = 0; i < rows; ++i)
      dense.push_back({i, d == 0 ? 1.0 + u(rng) : 2 * u(rng) - 1});
    columns.push_back(dense);
  }
  for (int j = 0; j < cols; ++j)
    columns[j].erase(std::remove_if(columns[j].begin(), columns[j].end(),
                                    [](const auto& e) { return e.first < 10; }),
                     columns[j].end());
  for (int i = 0; i < 10; ++i) columns.push_back({{i, 1.0}});
  const GoldenLp g = constructed_lp(rows, columns, 9, {cols});
  const LpSolution s = solve(g.model);
  std::printf("  dense columns: %d iterations, %s\n", s.iterations,
              s.message.c_str());
  expect_optimal(g.model, s, g.objective, g.tolerance,
                 std::max(1.0, std::abs(g.objective)));
}

TEST(InteriorPoint, RankDeficientRows) {
  // Row 200 duplicates row 3 and row 201 is the sum of rows 5 and 6, with
  // consistent right-hand sides: the feasible set and the optimum are
  // unchanged but A has two dependent rows.
  const GoldenLp g = random_lp_with_known_optimum(200, 600, 0.02, 2, 10);
  std::vector<Column> cols = columns_of(g.model);
  std::vector<double> rhs = g.model.rhs;
  for (Column& col : cols) {
    double dup = 0.0, sum = 0.0;
    for (const auto& [i, a] : col) {
      if (i == 3) dup += a;
      if (i == 5 || i == 6) sum += a;
    }
    if (dup != 0.0) col.push_back({200, dup});
    if (sum != 0.0) col.push_back({201, sum});
  }
  rhs.push_back(rhs[3]);
  rhs.push_back(rhs[5] + rhs[6]);
  const LpModel m = rebuild(202, rhs, cols, g.model.cost, g.model.free);
  const LpSolution s = solve(m);
  expect_optimal(m, s, g.objective, g.tolerance,
                 std::max(1.0, std::abs(g.objective)));
}

TEST(InteriorPoint, ExtremeScaling) {
  const GoldenLp g = random_lp_with_known_optimum(200, 600, 0.02, 4, 10);
  {
    SCOPED_TRACE("costs x 1e6");
    LpModel m = g.model;
    for (double& c : m.cost) c *= 1e6;
    const LpSolution s = solve(m);
    expect_optimal(m, s, 1e6 * g.objective, g.tolerance,
                   std::abs(1e6 * g.objective));
  }
  {
    SCOPED_TRACE("rhs x 1e-6");
    LpModel m = g.model;
    for (double& b : m.rhs) b *= 1e-6;
    const LpSolution s = solve(m);
    expect_optimal(m, s, 1e-6 * g.objective, g.tolerance,
                   std::abs(1e-6 * g.objective));
    // Same relative accuracy as the unscaled problem, not just 1e-7
    // absolute.
    const std::vector<double> ax = times(m, s.x);
    double primal = 0.0;
    for (int i = 0; i < m.rows; ++i)
      primal = std::max(primal, std::abs(ax[i] - m.rhs[i]));
    EXPECT_LE(primal, 1e-7 * inf_norm(m.rhs));
  }
  {
    SCOPED_TRACE("one row x 1e5, one column x 1e-4");
    LpModel m = g.model;
    for (int j = 0; j < m.columns(); ++j)
      for (int k = m.column_start[j]; k < m.column_start[j + 1]; ++k) {
        if (m.row_index[k] == 7) m.value[k] *= 1e5;
        if (j == 20) m.value[k] *= 1e-4;
      }
    m.rhs[7] *= 1e5;
    m.cost[20] *= 1e-4;
    const LpSolution s = solve(m);
    expect_optimal(m, s, g.objective, g.tolerance,
                   std::max(1.0, std::abs(g.objective)));
  }
}

TEST(InteriorPoint, InfeasibleRandomLps) {
  const GoldenLp g = random_lp_with_known_optimum(200, 600, 0.02, 6);
  {
    SCOPED_TRACE("row 0 repeated with a different right-hand side");
    std::vector<Column> cols = columns_of(g.model);
    std::vector<double> rhs = g.model.rhs;
    for (Column& col : cols)
      for (const auto& [i, a] : Column(col))
        if (i == 0) col.push_back({200, a});
    rhs.push_back(rhs[0] + 1.0);
    const LpModel m = rebuild(201, rhs, cols, g.model.cost, g.model.free);
    const LpSolution s = solve(m);
    std::printf("  contradicting row: %d iterations, %s\n", s.iterations,
                s.message.c_str());
    expect_infeasibility_certificate(m, s);
  }
  {
    SCOPED_TRACE("sum of all (non-negative) columns = -1");
    std::vector<Column> cols = columns_of(g.model);
    std::vector<double> rhs = g.model.rhs;
    for (Column& col : cols) col.push_back({200, 0.5 + 0.001 * col.size()});
    rhs.push_back(-1.0);
    const LpModel m = rebuild(201, rhs, cols, g.model.cost, g.model.free);
    const LpSolution s = solve(m);
    std::printf("  negative-sum row: %d iterations, %s\n", s.iterations,
                s.message.c_str());
    expect_infeasibility_certificate(m, s);
  }
}

TEST(InteriorPoint, UnboundedRandomLp) {
  // A column equal to column 0 with cost -1 and one equal to -column 0
  // with cost 0: the original optimum stays feasible and e_k + e_{k+1} is
  // a ray with A d = 0 and c^T d = -1.
  const GoldenLp g = random_lp_with_known_optimum(200, 600, 0.02, 8, 5);
  LpModel m = g.model;
  Column a0, minus_a0;
  for (int k = m.column_start[10]; k < m.column_start[11]; ++k) {
    a0.push_back({m.row_index[k], m.value[k]});
    minus_a0.push_back({m.row_index[k], -m.value[k]});
  }
  m.add_column(-1.0, a0);
  m.add_column(0.0, minus_a0);
  const LpSolution s = solve(m);
  std::printf("  unbounded: %d iterations, %s\n", s.iterations,
              s.message.c_str());
  expect_unboundedness_certificate(m, s);
}

TEST(InteriorPoint, MalformedModelIsReported) {
  LpModel m(2);
  m.rhs = {1, 1};
  m.add_column(1, {{0, 1}, {2, 1}});  // row 2 does not exist
  LpSolution s = solve(m);
  EXPECT_EQ(s.termination, LpTermination::kNumericalFailure);
  EXPECT_NE(s.message.find("row"), std::string::npos) << s.message;

  LpModel nan(1);
  nan.rhs = {1};
  nan.add_column(std::nan(""), {{0, 1}});
  s = solve(nan);
  EXPECT_EQ(s.termination, LpTermination::kNumericalFailure);
}

TEST(InteriorPoint, EmptyProblems) {
  LpModel none(2);
  LpSolution s = solve(none);
  EXPECT_EQ(s.termination, LpTermination::kOptimal) << s.message;
  EXPECT_EQ(s.y.size(), 2u);

  LpModel contradiction(1);
  contradiction.rhs = {3};
  s = solve(contradiction);
  expect_infeasibility_certificate(contradiction, s);

  LpModel no_rows(0);
  no_rows.add_column(2.0, {});
  no_rows.add_column(0.0, {}, true);
  s = solve(no_rows);
  EXPECT_EQ(s.termination, LpTermination::kOptimal) << s.message;
  EXPECT_EQ(s.objective, 0.0);

  no_rows.add_column(-1.0, {});
  s = solve(no_rows);
  expect_unboundedness_certificate(no_rows, s);
}

TEST(InteriorPoint, IterationLimitIsReported) {
  const GoldenLp g = random_lp_with_known_optimum(200, 600, 0.02, 2);
  LpOptions options;
  options.max_iterations = 2;
  const LpSolution s = solve(g.model, options);
  EXPECT_EQ(s.termination, LpTermination::kIterationLimit) << s.message;
  EXPECT_EQ(s.iterations, 2);
}

}  // namespace
}  // namespace rampart::dlo
