// Levenberg–Marquardt for the small-strain laws (eqs 6.11, 6.12).
//
// Stages: check the runs → starting values by profiling the one
// non-linear parameter (M0 or a) over a log grid, with a linear regression
// in ln G0 for the rest → Levenberg–Marquardt in internal parameters →
// covariance at the optimum → natural parameters by the delta method.
//
// Internal parameters remove the constraints instead of policing them:
//   eq 6.11  q = (ln alpha, u, m, r),  M0 = min Mn - s exp(u)
//   eq 6.12  q = (ln A, v, n),         a  = max e  + s exp(v)
// with s the spread of Mn (or e) so u, v are O(1) whatever the units.
// Every Mn - M0 = (Mn - min Mn) + s exp(u) is then a sum of non-negative
// terms, positive for any finite u and free of cancellation near the
// bound; a step that overflows exp is rejected like any uphill step.
//
// With 3–4 parameters everything is dense and tiny. Steps are solved by
// Householder QR of the damped system [J; sqrt(lambda) D] rather than the
// normal equations, which would square the conditioning of columns as
// alike as 1 and ln sigma0.
#include "rampart/compare/biaxial/small_strain_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace rampart::compare {
namespace {

using Vec = std::vector<double>;

// Row-major dense matrix, rows >= cols in every use here.
struct Dense {
  int rows = 0;
  int cols = 0;
  Vec a;
  Dense(int r, int c) : rows(r), cols(c), a(static_cast<size_t>(r) * c) {}
  double& operator()(int i, int j) {
    return a[static_cast<size_t>(i) * cols + j];
  }
  double operator()(int i, int j) const {
    return a[static_cast<size_t>(i) * cols + j];
  }
};

// Householder QR in place: on return the upper triangle of `m` is R and
// `b` holds Q^T b. False when a column is numerically a combination of the
// earlier ones (|R_kk| <= rank_tol times that column's original norm).
bool householder_qr(Dense& m, Vec& b, double rank_tol) {
  for (int k = 0; k < m.cols; ++k) {
    double orig = 0.0;
    for (int i = 0; i < m.rows; ++i) orig += m(i, k) * m(i, k);
    double norm = 0.0;
    for (int i = k; i < m.rows; ++i) norm += m(i, k) * m(i, k);
    norm = std::sqrt(norm);
    if (!(norm > rank_tol * std::sqrt(orig))) return false;
    const double alpha = m(k, k) > 0.0 ? -norm : norm;
    Vec v(m.rows - k);
    for (int i = k; i < m.rows; ++i) v[i - k] = m(i, k);
    v[0] -= alpha;
    double vv = 0.0;
    for (double x : v) vv += x * x;
    if (vv > 0.0) {
      for (int j = k + 1; j < m.cols; ++j) {
        double dot = 0.0;
        for (int i = k; i < m.rows; ++i) dot += v[i - k] * m(i, j);
        const double f = 2.0 * dot / vv;
        for (int i = k; i < m.rows; ++i) m(i, j) -= f * v[i - k];
      }
      double dot = 0.0;
      for (int i = k; i < m.rows; ++i) dot += v[i - k] * b[i];
      const double f = 2.0 * dot / vv;
      for (int i = k; i < m.rows; ++i) b[i] -= f * v[i - k];
    }
    m(k, k) = alpha;
    for (int i = k + 1; i < m.rows; ++i) m(i, k) = 0.0;
  }
  return true;
}

// x = argmin |m x - b|; false when m is rank deficient.
bool least_squares(Dense m, Vec b, Vec* x) {
  if (!householder_qr(m, b, 1e-12)) return false;
  x->assign(m.cols, 0.0);
  for (int k = m.cols - 1; k >= 0; --k) {
    double s = b[k];
    for (int j = k + 1; j < m.cols; ++j) s -= m(k, j) * (*x)[j];
    (*x)[k] = s / m(k, k);
  }
  return true;
}

// (J^T J)^-1 from the QR of J with unit-norm columns, so the rank test
// does not depend on the parameters' units. False when rank deficient.
bool inverse_normal_matrix(const Dense& jac, Dense* inv) {
  const int n = jac.cols;
  Dense m = jac;
  Vec norms(n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m.rows; ++i) norms[j] += m(i, j) * m(i, j);
    norms[j] = std::sqrt(norms[j]);
    if (!(norms[j] > 0.0)) return false;
    for (int i = 0; i < m.rows; ++i) m(i, j) /= norms[j];
  }
  Vec unused(m.rows, 0.0);
  // 1e-10: beyond a condition number of ~1e10 the standard errors would
  // be rounding noise rather than an estimate.
  if (!householder_qr(m, unused, 1e-10)) return false;
  Dense rinv(n, n);  // R^-1, upper triangular
  for (int c = 0; c < n; ++c) {
    for (int k = c; k >= 0; --k) {
      double s = k == c ? 1.0 : 0.0;
      for (int j = k + 1; j <= c; ++j) s -= m(k, j) * rinv(j, c);
      rinv(k, c) = s / m(k, k);
    }
  }
  *inv = Dense(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double s = 0.0;
      for (int k = std::max(i, j); k < n; ++k) s += rinv(i, k) * rinv(j, k);
      (*inv)(i, j) = s / (norms[i] * norms[j]);
    }
  }
  return true;
}

double dot(const Vec& x, const Vec& y) {
  double s = 0.0;
  for (size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
  return s;
}

// A law in internal parameters q.
struct Problem {
  std::vector<std::string> names;
  // Residuals ln G0_model - ln G0 and (when jac is set) their Jacobian;
  // false when anything is non-finite.
  std::function<bool(const Vec& q, Vec* r, Dense* jac)> evaluate;
  // Natural parameters and their derivatives d(theta_i)/d(q_i): every map
  // here acts on one parameter at a time, so the Jacobian is diagonal.
  std::function<void(const Vec& q, Vec* theta, Vec* dtheta)> natural;
};

struct LmOutcome {
  FitStatus status = FitStatus::kIterationLimit;
  Vec q;
  Vec r;
  Dense jac{0, 0};
  int iterations = 0;
};

bool finite(const Vec& v) {
  return std::all_of(v.begin(), v.end(),
                     [](double x) { return std::isfinite(x); });
}

LmOutcome levenberg_marquardt(const Problem& p, Vec q0,
                              const SmallStrainFitOptions& o, int points) {
  const int n = static_cast<int>(q0.size());
  LmOutcome out;
  out.q = std::move(q0);
  out.jac = Dense(points, n);
  if (!p.evaluate(out.q, &out.r, &out.jac) || !finite(out.jac.a)) {
    out.status = FitStatus::kNumericalFailure;
    return out;
  }
  double ssr = dot(out.r, out.r);
  // Marquardt's scaling: damping along each column's own size, kept at its
  // running maximum (as MINPACK) so the damping does not chase the
  // Jacobian around.
  Vec scale(n, 0.0);
  auto update_scale = [&] {
    for (int j = 0; j < n; ++j) {
      double s = 0.0;
      for (int i = 0; i < points; ++i) s += out.jac(i, j) * out.jac(i, j);
      scale[j] = std::max(scale[j], std::sqrt(s));
      if (!(scale[j] > 0.0)) scale[j] = 1.0;
    }
  };
  update_scale();
  double lambda = 1e-3;
  double nu = 2.0;
  Vec r_new(points);
  Dense jac_new(points, n);
  for (int iter = 1; iter <= o.max_iterations; ++iter) {
    if (ssr == 0.0) {
      out.status = FitStatus::kConverged;
      return out;
    }
    // Gradient test: the largest cosine between the residual vector and a
    // Jacobian column (scale-free, MINPACK's gtol).
    double worst_cos = 0.0;
    for (int j = 0; j < n; ++j) {
      double g = 0.0, c = 0.0;
      for (int i = 0; i < points; ++i) {
        g += out.jac(i, j) * out.r[i];
        c += out.jac(i, j) * out.jac(i, j);
      }
      if (c > 0.0)
        worst_cos = std::max(worst_cos, std::abs(g) / std::sqrt(c * ssr));
    }
    if (worst_cos <= o.gradient_tolerance) {
      out.status = FitStatus::kConverged;
      return out;
    }

    out.iterations = iter;
    Dense aug(points + n, n);
    Vec rhs(points + n, 0.0);
    for (int i = 0; i < points; ++i) {
      for (int j = 0; j < n; ++j) aug(i, j) = out.jac(i, j);
      rhs[i] = -out.r[i];
    }
    for (int j = 0; j < n; ++j)
      aug(points + j, j) = std::sqrt(lambda) * scale[j];
    Vec step;
    if (!least_squares(aug, rhs, &step) || !finite(step)) {
      out.status = FitStatus::kNumericalFailure;
      return out;
    }
    // A step this small, accepted or not, cannot change the answer.
    if (std::sqrt(dot(step, step)) <=
        o.step_tolerance * (std::sqrt(dot(out.q, out.q)) + o.step_tolerance)) {
      out.status = FitStatus::kConverged;
      return out;
    }
    Vec q_new = out.q;
    for (int j = 0; j < n; ++j) q_new[j] += step[j];
    double predicted = ssr;  // SSR of the linear model at the step
    {
      double lin = 0.0;
      for (int i = 0; i < points; ++i) {
        double ri = out.r[i];
        for (int j = 0; j < n; ++j) ri += out.jac(i, j) * step[j];
        lin += ri * ri;
      }
      predicted -= lin;
    }
    const bool evaluated =
        p.evaluate(q_new, &r_new, &jac_new) && finite(jac_new.a);
    const double ssr_new = evaluated ? dot(r_new, r_new) : 0.0;
    if (evaluated && ssr_new < ssr && predicted > 0.0) {
      const double rho = (ssr - ssr_new) / predicted;
      out.q = std::move(q_new);
      std::swap(out.r, r_new);
      std::swap(out.jac, jac_new);
      ssr = ssr_new;
      update_scale();
      // Nielsen's update: shrinks the damping smoothly when the linear
      // model predicts well instead of the 10x jumps of the original.
      const double t = 2.0 * rho - 1.0;
      lambda *= std::max(1.0 / 3.0, 1.0 - t * t * t);
      nu = 2.0;
    } else {
      lambda *= nu;
      nu *= 2.0;
      if (!std::isfinite(lambda)) {
        out.status = FitStatus::kNumericalFailure;
        return out;
      }
    }
  }
  out.status = FitStatus::kIterationLimit;
  return out;
}

std::string describe(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

FitResult failure(FitStatus status, std::string message, int points) {
  FitResult out;
  out.status = status;
  out.message = std::move(message);
  out.points = points;
  return out;
}

// Checks shared by both laws; `extra` validates the law's own column.
bool check_runs(const std::vector<SmallStrainRun>& runs, int parameters,
                const SmallStrainFitOptions& o,
                const std::function<std::string(const SmallStrainRun&)>& extra,
                FitResult* fail) {
  const int points = static_cast<int>(runs.size());
  Invalid why;
  if (!o.validate(&why)) {
    *fail = failure(FitStatus::kInvalidOptions, why.message(), points);
    return false;
  }
  if (points < parameters + 1) {
    *fail = failure(
        FitStatus::kTooFewPoints,
        std::to_string(points) + " runs: " + std::to_string(parameters) +
            " parameters need at least " + std::to_string(parameters + 1) +
            " runs to estimate their errors",
        points);
    return false;
  }
  for (int i = 0; i < points; ++i) {
    const SmallStrainRun& run = runs[i];
    std::string bad;
    if (!(std::isfinite(run.G0) && run.G0 > 0.0)) {
      bad = "G0 = " + describe(run.G0) + ": must be finite and positive";
    } else if (!(std::isfinite(run.sigma0) && run.sigma0 > 0.0)) {
      bad =
          "sigma0 = " + describe(run.sigma0) + ": must be finite and positive";
    } else {
      bad = extra(run);
    }
    if (!bad.empty()) {
      *fail = failure(FitStatus::kInvalidRun,
                      "run " + std::to_string(i) + ": " + bad, points);
      return false;
    }
  }
  return true;
}

int distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return static_cast<int>(std::unique(v.begin(), v.end()) - v.begin());
}

// Profile grid for the non-linear parameter: s exp(u) from 1e-4 s to 1e4 s
// in quarter decades covers any bound distance the data can resolve, and
// is fine enough that Levenberg–Marquardt starts in the optimum's basin.
Vec profile_grid() {
  Vec t;
  for (int k = 0; k <= 32; ++k) t.push_back(std::pow(10.0, -4.0 + 0.25 * k));
  return t;
}

FitResult finish(const Problem& p, const LmOutcome& lm, const Vec& y,
                 int points) {
  const int n = static_cast<int>(lm.q.size());
  FitResult out;
  out.points = points;
  out.iterations = lm.iterations;
  out.status = lm.status;
  const double ssr = dot(lm.r, lm.r);
  out.rms_residual = std::sqrt(ssr / points);
  double mean = 0.0;
  for (double v : y) mean += v / points;
  double sst = 0.0;
  for (double v : y) sst += (v - mean) * (v - mean);
  out.r_squared = sst > 0.0 ? 1.0 - ssr / sst : 1.0;

  Vec theta, dtheta;
  p.natural(lm.q, &theta, &dtheta);
  Dense inv(n, n);
  const bool have_cov = inverse_normal_matrix(lm.jac, &inv);
  const double s2 = ssr / (points - n);
  out.covariance.assign(static_cast<size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Delta method with the diagonal map theta_i(q_i).
      out.covariance[static_cast<size_t>(i) * n + j] =
          have_cov ? s2 * inv(i, j) * dtheta[i] * dtheta[j] : 0.0;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double var = out.covariance[static_cast<size_t>(i) * n + i];
    out.parameters.push_back({p.names[i], theta[i], std::sqrt(var)});
  }

  if (lm.status == FitStatus::kConverged && !finite(theta)) {
    out.status = FitStatus::kNumericalFailure;
  } else if (lm.status == FitStatus::kConverged && !have_cov) {
    out.status = FitStatus::kNotIdentifiable;
  }
  out.ok = out.status == FitStatus::kConverged;
  switch (out.status) {
    case FitStatus::kConverged:
      out.message = "converged after " + std::to_string(lm.iterations) +
                    " iterations; rms ln G0 residual " +
                    describe(out.rms_residual);
      break;
    case FitStatus::kNotIdentifiable:
      out.message =
          "the runs do not determine every parameter (the Jacobian at the "
          "optimum is rank deficient)";
      break;
    case FitStatus::kIterationLimit:
      out.message = "no convergence within " + std::to_string(lm.iterations) +
                    " iterations; parameters are the last iterate";
      break;
    default:
      out.message =
          "the model could not be evaluated near the iterate (overflow)";
      break;
  }
  return out;
}

}  // namespace

bool SmallStrainFitOptions::validate(Invalid* why) const {
  if (max_iterations < 1)
    return refuse(why, "max_iterations", max_iterations, "must be at least 1");
  if (!(step_tolerance >= 0.0 && step_tolerance < 1.0))
    return refuse(why, "step_tolerance", step_tolerance, "must be in [0, 1)");
  if (!(gradient_tolerance >= 0.0 && gradient_tolerance < 1.0))
    return refuse(why, "gradient_tolerance", gradient_tolerance,
                  "must be in [0, 1)");
  return true;
}

const char* fit_status_name(FitStatus status) {
  switch (status) {
    case FitStatus::kConverged:
      return "converged";
    case FitStatus::kInvalidOptions:
      return "invalid-options";
    case FitStatus::kTooFewPoints:
      return "too-few-points";
    case FitStatus::kInvalidRun:
      return "invalid-run";
    case FitStatus::kNotIdentifiable:
      return "not-identifiable";
    case FitStatus::kIterationLimit:
      return "iteration-limit";
    case FitStatus::kNumericalFailure:
      return "numerical-failure";
  }
  return "unknown";
}

FitResult fit_coordination_law(const std::vector<SmallStrainRun>& runs,
                               const SmallStrainFitOptions& options) {
  FitResult fail;
  const auto check_mn = [](const SmallStrainRun& run) -> std::string {
    if (std::isfinite(run.coordination)) return {};
    return "coordination = " + describe(run.coordination) + ": must be finite";
  };
  if (!check_runs(runs, 4, options, check_mn, &fail)) return fail;
  const int points = static_cast<int>(runs.size());

  Vec mn, lns, y;
  for (const SmallStrainRun& run : runs) {
    mn.push_back(run.coordination);
    lns.push_back(std::log(run.sigma0));
    y.push_back(std::log(run.G0));
  }
  if (distinct(mn) < 3) {
    return failure(FitStatus::kNotIdentifiable,
                   "alpha, M0 and m need at least three distinct "
                   "coordination numbers",
                   points);
  }
  if (distinct(lns) < 2) {
    return failure(FitStatus::kNotIdentifiable,
                   "all runs have the same sigma0, so r cannot be fitted",
                   points);
  }
  const double mn_min = *std::min_element(mn.begin(), mn.end());
  const double spread = *std::max_element(mn.begin(), mn.end()) - mn_min;

  Problem p;
  p.names = {"alpha", "M0", "m", "r"};
  p.evaluate = [&](const Vec& q, Vec* r, Dense* jac) {
    const double gap = spread * std::exp(q[1]);  // min Mn - M0
    r->resize(points);
    for (int i = 0; i < points; ++i) {
      const double x = (mn[i] - mn_min) + gap;  // Mn - M0 > 0
      const double lx = std::log(x);
      (*r)[i] = q[0] + q[2] * lx + q[3] * lns[i] - y[i];
      if (jac) {
        (*jac)(i, 0) = 1.0;
        (*jac)(i, 1) = q[2] * gap / x;
        (*jac)(i, 2) = lx;
        (*jac)(i, 3) = lns[i];
      }
    }
    return finite(*r);
  };
  p.natural = [&](const Vec& q, Vec* theta, Vec* d) {
    const double gap = spread * std::exp(q[1]);
    *theta = {std::exp(q[0]), mn_min - gap, q[2], q[3]};
    *d = {std::exp(q[0]), -gap, 1.0, 1.0};
  };

  // Given M0 the law is linear in (ln alpha, m, r).
  Vec best;
  double best_ssr = std::numeric_limits<double>::infinity();
  for (double t : profile_grid()) {
    Dense a(points, 3);
    for (int i = 0; i < points; ++i) {
      a(i, 0) = 1.0;
      a(i, 1) = std::log((mn[i] - mn_min) + spread * t);
      a(i, 2) = lns[i];
    }
    Vec c;
    if (!least_squares(a, y, &c)) continue;
    Vec q = {c[0], std::log(t), c[1], c[2]};
    Vec r;
    if (!p.evaluate(q, &r, nullptr)) continue;
    const double ssr = dot(r, r);
    if (ssr < best_ssr) {
      best_ssr = ssr;
      best = q;
    }
  }
  if (best.empty()) {
    return failure(FitStatus::kNotIdentifiable,
                   "no starting point: ln(Mn - M0) and ln sigma0 are "
                   "collinear over these runs",
                   points);
  }
  return finish(p, levenberg_marquardt(p, best, options, points), y, points);
}

FitResult fit_void_ratio_law(const std::vector<SmallStrainRun>& runs,
                             const SmallStrainFitOptions& options) {
  FitResult fail;
  const auto check_e = [](const SmallStrainRun& run) -> std::string {
    if (std::isfinite(run.void_ratio) && run.void_ratio >= 0.0) return {};
    return "void_ratio = " + describe(run.void_ratio) +
           ": must be finite and non-negative";
  };
  if (!check_runs(runs, 3, options, check_e, &fail)) return fail;
  const int points = static_cast<int>(runs.size());

  Vec e, lns, y;
  for (const SmallStrainRun& run : runs) {
    e.push_back(run.void_ratio);
    lns.push_back(std::log(run.sigma0));
    y.push_back(std::log(run.G0));
  }
  if (distinct(e) < 2) {
    return failure(FitStatus::kNotIdentifiable,
                   "a needs at least two distinct void ratios", points);
  }
  if (distinct(lns) < 2) {
    return failure(FitStatus::kNotIdentifiable,
                   "all runs have the same sigma0, so n cannot be fitted",
                   points);
  }
  const double e_max = *std::max_element(e.begin(), e.end());
  const double spread = e_max - *std::min_element(e.begin(), e.end());

  Problem p;
  p.names = {"A", "a", "n"};
  p.evaluate = [&](const Vec& q, Vec* r, Dense* jac) {
    const double gap = spread * std::exp(q[1]);  // a - max e
    r->resize(points);
    for (int i = 0; i < points; ++i) {
      const double x = (e_max - e[i]) + gap;  // a - e > 0
      (*r)[i] =
          q[0] + 2.0 * std::log(x) - std::log1p(e[i]) + q[2] * lns[i] - y[i];
      if (jac) {
        (*jac)(i, 0) = 1.0;
        (*jac)(i, 1) = 2.0 * gap / x;
        (*jac)(i, 2) = lns[i];
      }
    }
    return finite(*r);
  };
  p.natural = [&](const Vec& q, Vec* theta, Vec* d) {
    const double gap = spread * std::exp(q[1]);
    *theta = {std::exp(q[0]), e_max + gap, q[2]};
    *d = {std::exp(q[0]), gap, 1.0};
  };

  // Given a the law is linear in (ln A, n).
  Vec best;
  double best_ssr = std::numeric_limits<double>::infinity();
  for (double t : profile_grid()) {
    Dense a(points, 2);
    Vec z(points);
    for (int i = 0; i < points; ++i) {
      a(i, 0) = 1.0;
      a(i, 1) = lns[i];
      z[i] =
          y[i] - 2.0 * std::log((e_max - e[i]) + spread * t) + std::log1p(e[i]);
    }
    Vec c;
    if (!least_squares(a, z, &c)) continue;
    Vec q = {c[0], std::log(t), c[1]};
    Vec r;
    if (!p.evaluate(q, &r, nullptr)) continue;
    const double ssr = dot(r, r);
    if (ssr < best_ssr) {
      best_ssr = ssr;
      best = q;
    }
  }
  if (best.empty()) {
    return failure(FitStatus::kNotIdentifiable,
                   "no starting point: the runs' sigma0 do not vary", points);
  }
  return finish(p, levenberg_marquardt(p, best, options, points), y, points);
}

}  // namespace rampart::compare
