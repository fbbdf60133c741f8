#include "rampart/compare/core/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace rampart::compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double student_t_quantile(double level, int dof) {
  if (!(level > 0.0 && level < 1.0) || dof < 1) return kNaN;
  const boost::math::students_t t(static_cast<double>(dof));
  return boost::math::quantile(t, 0.5 + 0.5 * level);
}

double MeanInterval::low() const {
  if (!shown()) return kNaN;
  const double l = mean - half_width;
  return positive && l < 0.0 ? 0.0 : l;
}

double MeanInterval::high() const { return shown() ? mean + half_width : kNaN; }

bool MeanInterval::low_capped() const {
  return shown() && positive && mean - half_width < 0.0;
}

MeanInterval mean_interval(const std::vector<double>& values, double level) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) {
    m.mean = m.sd = m.half_width = m.min = m.max = kNaN;
    return m;
  }
  double sum = 0.0;
  m.min = m.max = values[0];
  for (double v : values) {
    sum += v;
    m.min = std::min(m.min, v);
    m.max = std::max(m.max, v);
  }
  m.mean = sum / m.n;
  if (m.n < 2) {
    m.sd = m.half_width = kNaN;
    return m;
  }
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  m.half_width = student_t_quantile(level, m.n - 1) * m.sd / std::sqrt(m.n);
  return m;
}

MeanInterval positive_mean_interval(const std::vector<double>& values,
                                    double level) {
  MeanInterval m = mean_interval(values, level);
  m.positive = true;
  return m;
}

nlohmann::json interval_json(const MeanInterval& m) {
  // Null only where n says why (no mean of no value, no spread of one, no
  // interval of fewer than three); a NaN of n values stays NaN for the
  // summary's finite check to refuse.
  auto v = [](double x, bool absent) {
    return absent ? nlohmann::json() : nlohmann::json(x);
  };
  nlohmann::json j = {{"mean", v(m.mean, m.n < 1)},
                      {"ci95_low", v(m.low(), !m.shown())},
                      {"ci95_high", v(m.high(), !m.shown())},
                      {"sd", v(m.sd, m.n < 2)},
                      {"min", v(m.min, m.n < 1)},
                      {"max", v(m.max, m.n < 1)},
                      {"n", m.n}};
  if (!m.shown())
    j["ci95_null_reason"] =
        "fewer than " + std::to_string(kMinValuesForInterval) +
        " values: no 95 % interval; min and max give the spread";
  if (m.positive) j["ci95_low_capped"] = m.low_capped();
  return j;
}

}  // namespace rampart::compare
