// Seed-to-seed statistics for DEM figures: the mean of independent runs
// with its Student-t confidence interval.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace rampart::compare {

// Two-sided quantile of Student's t: t such that P(|T| <= t) = level for
// `dof` degrees of freedom (dof >= 1, level in (0, 1)). NaN otherwise.
double student_t_quantile(double level, int dof);

struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); NaN for n < 2
  double half_width = 0.0;  // t_{level, n-1} sd / sqrt(n); NaN for n < 2
  double low() const { return mean - half_width; }
  double high() const { return mean + half_width; }
};

// Mean and its confidence interval (default 95 %) over the values; an
// empty list gives n = 0 and NaN fields.
MeanInterval mean_interval(const std::vector<double>& values,
                           double level = 0.95);

// {"mean", "ci95_low", "ci95_high", "sd", "n"}: the mean null for n = 0,
// the interval and sd null for n < 2 (n says why); a NaN of n values is
// kept, for the summary's finite check (core/finite_summary.hpp).
nlohmann::json interval_json(const MeanInterval& m);

}  // namespace rampart::compare
