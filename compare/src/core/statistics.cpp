// Student-t quantiles by bisection on the distribution function, written
// with the regularised incomplete beta function (continued fraction,
// modified Lentz): P(|T| <= t) = 1 - I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
#include "rampart/compare/core/statistics.hpp"

#include <cmath>
#include <limits>

namespace rampart::compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of I_x(a, b) (Numerical analysis texts, Lentz's
// method); converges fast for x < (a + 1) / (a + b + 2).
double beta_fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-15) break;
  }
  return h;
}

double regularised_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
               a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

// P(|T| <= t).
double two_sided(double t, int dof) {
  const double v = dof;
  return 1.0 - regularised_beta(0.5 * v, 0.5, v / (v + t * t));
}

}  // namespace

double student_t_quantile(double level, int dof) {
  if (!(level > 0.0 && level < 1.0) || dof < 1) return kNaN;
  double lo = 0.0, hi = 1.0;
  while (two_sided(hi, dof) < level) hi *= 2.0;  // dof 1, 99.9 %: ~637
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (two_sided(mid, dof) < level ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval mean_interval(const std::vector<double>& values, double level) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) {
    m.mean = m.sd = m.half_width = kNaN;
    return m;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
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

nlohmann::json interval_json(const MeanInterval& m) {
  // Null only where n says why (no mean of no value, no spread of one); a
  // NaN of n values stays NaN for the summary's finite check to refuse.
  auto v = [](double x, bool absent) {
    return absent ? nlohmann::json() : nlohmann::json(x);
  };
  return {{"mean", v(m.mean, m.n < 1)},
          {"ci95_low", v(m.low(), m.n < 2)},
          {"ci95_high", v(m.high(), m.n < 2)},
          {"sd", v(m.sd, m.n < 2)},
          {"n", m.n}};
}

}  // namespace rampart::compare
