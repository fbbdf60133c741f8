// Golden table of linear programs with known answers, shared by the tests
// of every LP backend (docs/architecture.md, conventions: one table, each
// entry with its tolerance and source).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rampart/dlo/lp.hpp"

namespace rampart::dlo::testing {

struct GoldenLp {
  std::string name;
  LpModel model;
  LpTermination expected;
  double objective = 0.0;   // when optimal
  double tolerance = 1e-8;  // relative on the objective
  std::string source;
};

// A random sparse LP whose optimum is known by construction: pick x* >= 0
// and z* >= 0 complementary (x*_j z*_j = 0), any y*, then b = A x* and
// c = A^T y* + z* make (x*, y*, z*) satisfy the optimality conditions, so
// the optimal value is c^T x* = b^T y*. A few columns are free (z* = 0).
inline GoldenLp random_lp_with_known_optimum(int rows, int cols, double density,
                                             std::uint64_t seed,
                                             int free_cols = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GoldenLp g;
  g.name = "random " + std::to_string(rows) + "x" + std::to_string(cols);
  g.model = LpModel(rows);
  std::vector<double> xs(cols), zs(cols), ys(rows);
  for (double& y : ys) y = 2 * u(rng) - 1;
  std::vector<std::vector<std::pair<int, double>>> column(cols);
  for (int j = 0; j < cols; ++j) {
    // Every row gets at least one entry (column j % rows), so A has full
    // row rank with high probability.
    column[j].push_back({j % rows, 1.0 + u(rng)});
    for (int i = 0; i < rows; ++i)
      if (i != j % rows && u(rng) < density)
        column[j].push_back({i, 2 * u(rng) - 1});
    const bool is_free = j < free_cols;
    const bool basic = is_free || u(rng) < 0.4;
    xs[j] = basic ? (is_free ? 2 * u(rng) - 1 : 0.5 + u(rng)) : 0.0;
    zs[j] = basic ? 0.0 : 0.1 + u(rng);
  }
  std::vector<double> b(rows, 0.0);
  double obj = 0.0;
  for (int j = 0; j < cols; ++j) {
    double c = zs[j];
    for (const auto& [i, a] : column[j]) {
      b[i] += a * xs[j];
      c += a * ys[i];
    }
    obj += c * xs[j];
    g.model.add_column(c, column[j], j < free_cols);
  }
  g.model.rhs = b;
  g.expected = LpTermination::kOptimal;
  g.objective = obj;
  g.tolerance = 1e-7;
  g.source = "constructed from optimality conditions";
  return g;
}

inline std::vector<GoldenLp> golden_lps() {
  std::vector<GoldenLp> t;
  {
    // min -x1 - x2, x1 + 2 x2 <= 4, 3 x1 + x2 <= 6 (slacks s1, s2): the
    // vertex x = (1.6, 1.2), objective -2.8 (hand solution).
    GoldenLp g{"two-constraint",
               LpModel(2),
               LpTermination::kOptimal,
               -2.8,
               1e-9,
               "hand"};
    g.model.rhs = {4, 6};
    g.model.add_column(-1, {{0, 1}, {1, 3}});
    g.model.add_column(-1, {{0, 2}, {1, 1}});
    g.model.add_column(0, {{0, 1}});
    g.model.add_column(0, {{1, 1}});
    t.push_back(std::move(g));
  }
  {
    // Free variable: min x1 + x2 with x1 - x3 = 1, x2 + x3 = 2, x3 free:
    // every feasible point costs 3 (non-unique optimum).
    GoldenLp g{"free variable", LpModel(2), LpTermination::kOptimal, 3.0, 1e-9,
               "hand"};
    g.model.rhs = {1, 2};
    g.model.add_column(1, {{0, 1}});
    g.model.add_column(1, {{1, 1}});
    g.model.add_column(0, {{0, -1}, {1, 1}}, true);
    t.push_back(std::move(g));
  }
  {
    // Degenerate vertex: min -x1 with x1 + x2 = 1, x1 + x3 = 1, x1 + x4 = 1:
    // x1 = 1, three tight constraints at one point; objective -1.
    GoldenLp g{"degenerate", LpModel(3), LpTermination::kOptimal,
               -1.0,         1e-9,       "hand"};
    g.model.rhs = {1, 1, 1};
    g.model.add_column(-1, {{0, 1}, {1, 1}, {2, 1}});
    for (int i = 0; i < 3; ++i) g.model.add_column(0, {{i, 1}});
    t.push_back(std::move(g));
  }
  {
    // Infeasible: x1 + x2 = -1 with x >= 0.
    GoldenLp g{"infeasible", LpModel(1), LpTermination::kInfeasible, 0, 0,
               "hand"};
    g.model.rhs = {-1};
    g.model.add_column(1, {{0, 1}});
    g.model.add_column(1, {{0, 1}});
    t.push_back(std::move(g));
  }
  {
    // Unbounded: min -x1 with x1 - x2 = 0, x >= 0 (ray x1 = x2 -> inf).
    GoldenLp g{"unbounded", LpModel(1), LpTermination::kUnbounded,
               0,           0,          "hand"};
    g.model.rhs = {0};
    g.model.add_column(-1, {{0, 1}});
    g.model.add_column(0, {{0, -1}});
    t.push_back(std::move(g));
  }
  t.push_back(random_lp_with_known_optimum(30, 80, 0.1, 1));
  t.push_back(random_lp_with_known_optimum(200, 600, 0.02, 2, 10));
  t.push_back(random_lp_with_known_optimum(1000, 5000, 0.003, 3, 20));
  return t;
}

}  // namespace rampart::dlo::testing
