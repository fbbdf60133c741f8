// Seed-to-seed statistics for DEM figures: the mean of independent runs
// with its Student-t confidence interval.
//
// The interval is t on the arithmetic mean, mean +- t_{0.975, n-1} s /
// sqrt(n) (Boost.Math's Student t quantile), shown from three values on:
// with two, t is 12.7 and the interval only restates that two seeds are
// too few, so the spread (smallest and largest value) stands in its place.
// For a quantity that cannot be negative (K, d/H) the lower end stops at
// 0, and the summary says when it did.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace rampart::compare {

// Two-sided quantile of Student's t: t such that P(|T| <= t) = level for
// `dof` degrees of freedom (dof >= 1, level in (0, 1)). NaN otherwise.
double student_t_quantile(double level, int dof);

// The fewest values a 95 % interval is shown for.
inline constexpr int kMinValuesForInterval = 3;

struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); NaN for n < 2
  double half_width = 0.0;  // t_{level, n-1} sd / sqrt(n); NaN for n < 2
  double min = 0.0, max = 0.0;  // the spread; NaN for n = 0
  bool positive = false;        // cannot be negative: low() stops at 0
  bool shown() const { return n >= kMinValuesForInterval; }
  // The interval's ends; NaN when it is not shown (n < 3).
  double low() const;
  double high() const;
  // Whether low() is the cap at 0 rather than mean - half_width.
  bool low_capped() const;
  // What a figure draws around the mean: the interval when it is shown,
  // else the spread.
  double band_low() const { return shown() ? low() : min; }
  double band_high() const { return shown() ? high() : max; }
};

// Mean and its confidence interval (default 95 %) over the values; an
// empty list gives n = 0 and NaN fields.
MeanInterval mean_interval(const std::vector<double>& values,
                           double level = 0.95);

// The same for a quantity that cannot be negative (MeanInterval::positive).
MeanInterval positive_mean_interval(const std::vector<double>& values,
                                    double level = 0.95);

// {"mean", "ci95_low", "ci95_high", "sd", "min", "max", "n"}; the interval
// null with "ci95_null_reason" for n < 3, sd null for n < 2, the mean and
// spread null for n = 0; "ci95_low_capped" for a positive quantity. A NaN
// of n values is kept, for the summary's finite check
// (core/finite_summary.hpp).
nlohmann::json interval_json(const MeanInterval& m);

}  // namespace rampart::compare
