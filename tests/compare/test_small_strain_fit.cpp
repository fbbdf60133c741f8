// The small-strain regressions (eqs 6.11, 6.12) on synthetic runs made
// from known parameters: exact recovery without noise, honest standard
// errors with noise, and the refusals for data that cannot be fitted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rampart/compare/biaxial/small_strain_fit.hpp"

namespace rampart::compare {
namespace {

constexpr double kAlpha = 2e5, kM0 = 2.5, kM = 1.5, kR = 0.5;
constexpr double kA = 3e4, kSmallA = 2.2, kN = 0.5;
const std::vector<double> kSigma = {200.0, 1000.0, 10000.0};  // Pa

double coordination_law(double mn, double sigma0, double m0 = kM0) {
  return kAlpha * std::pow(mn - m0, kM) * std::pow(sigma0, kR);
}

double void_ratio_law(double e, double sigma0) {
  return kA * (kSmallA - e) * (kSmallA - e) / (1.0 + e) * std::pow(sigma0, kN);
}

// Multiplicative noise exp(0.02 z), z uniform with unit variance, from
// std::minstd_rand, whose output sequence the standard fixes, mapped to
// [0, 1) by hand (the std distributions differ between libraries).
class Noise {
 public:
  explicit Noise(std::uint32_t seed = 20240611u) : engine_(seed) {}
  double factor() {
    const double u = static_cast<double>(engine_() - 1) / 2147483646.0;
    return std::exp(0.02 * std::sqrt(3.0) * (2.0 * u - 1.0));
  }

 private:
  std::minstd_rand engine_;
};

// 7 coordination numbers in [3, 4.5] at each of the three pressures.
std::vector<SmallStrainRun> coordination_runs(Noise* noise = nullptr,
                                              double m0 = kM0) {
  std::vector<SmallStrainRun> runs;
  for (double s : kSigma) {
    for (int k = 0; k <= 6; ++k) {
      const double mn = 3.0 + 0.25 * k;
      double g = coordination_law(mn, s, m0);
      if (noise) g *= noise->factor();
      runs.push_back({g, s, mn, 0.0});
    }
  }
  return runs;
}

// 7 void ratios in [0.15, 0.3] at each of the three pressures.
std::vector<SmallStrainRun> void_ratio_runs(Noise* noise = nullptr) {
  std::vector<SmallStrainRun> runs;
  for (double s : kSigma) {
    for (int k = 0; k <= 6; ++k) {
      const double e = 0.15 + 0.025 * k;
      double g = void_ratio_law(e, s);
      if (noise) g *= noise->factor();
      runs.push_back({g, s, 0.0, e});
    }
  }
  return runs;
}

double relative_error(double got, double want) {
  return std::abs(got - want) / std::abs(want);
}

// (J^T J)^-1 by Gauss–Jordan with partial pivoting, written independently
// of the library's QR so the standard errors are checked by another route.
std::vector<double> inverse_normal_matrix(
    const std::vector<std::vector<double>>& jac) {
  const size_t n = jac.front().size();
  std::vector<std::vector<double>> m(n, std::vector<double>(2 * n, 0.0));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      for (const auto& row : jac) m[i][j] += row[i] * row[j];
    }
    m[i][n + i] = 1.0;
  }
  for (size_t c = 0; c < n; ++c) {
    size_t pivot = c;
    for (size_t i = c + 1; i < n; ++i) {
      if (std::abs(m[i][c]) > std::abs(m[pivot][c])) pivot = i;
    }
    std::swap(m[c], m[pivot]);
    const double d = m[c][c];
    for (double& v : m[c]) v /= d;
    for (size_t i = 0; i < n; ++i) {
      if (i == c) continue;
      const double f = m[i][c];
      for (size_t j = 0; j < 2 * n; ++j) m[i][j] -= f * m[c][j];
    }
  }
  std::vector<double> inv(n * n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) inv[i * n + j] = m[i][n + j];
  }
  return inv;
}

TEST(SmallStrainFit, CoordinationLawRecoversExactParameters) {
  const FitResult fit = fit_coordination_law(coordination_runs());
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.status, FitStatus::kConverged);
  EXPECT_EQ(fit.points, 21);
  ASSERT_EQ(fit.parameters.size(), 4u);
  EXPECT_EQ(fit.parameters[0].name, "alpha");
  EXPECT_EQ(fit.parameters[1].name, "M0");
  // Noise-free data has a zero-residual optimum; 1e-6 relative leaves
  // room for the conditioning of alpha-M0-m (measured 2e-12, alpha).
  const double want[] = {kAlpha, kM0, kM, kR};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(relative_error(fit.parameters[i].value, want[i]), 1e-6)
        << fit.parameters[i].name;
  }
  // Rounding level in ln G0 (values ~15; measured 1.5e-13).
  EXPECT_LT(fit.rms_residual, 1e-10);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
  // Gauss–Newton is quadratic at a zero-residual optimum: a dozen steps
  // (measured 7), far below the cap of 200.
  EXPECT_LT(fit.iterations, 30);
}

TEST(SmallStrainFit, VoidRatioLawRecoversExactParameters) {
  const FitResult fit = fit_void_ratio_law(void_ratio_runs());
  ASSERT_TRUE(fit.ok) << fit.message;
  ASSERT_EQ(fit.parameters.size(), 3u);
  EXPECT_EQ(fit.parameters[1].name, "a");
  // Tolerances as for eq 6.11 (measured 3e-15 relative, 10 iterations).
  const double want[] = {kA, kSmallA, kN};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(relative_error(fit.parameters[i].value, want[i]), 1e-6)
        << fit.parameters[i].name;
  }
  EXPECT_LT(fit.rms_residual, 1e-10);
  EXPECT_LT(fit.iterations, 30);
}

// M0 0.01 below the smallest Mn: the law is steep there and a naive step
// would cross the bound; the reparametrisation keeps every Mn - M0 > 0.
// Tolerance as for the exact fits (measured 4e-15).
TEST(SmallStrainFit, CoordinationLawNearTheBound) {
  const FitResult fit = fit_coordination_law(coordination_runs(nullptr, 2.99));
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_LT(fit.parameters[1].value, 3.0);
  EXPECT_LT(relative_error(fit.parameters[1].value, 2.99), 1e-6);
  EXPECT_LT(relative_error(fit.parameters[2].value, kM), 1e-6);
}

// 2 % multiplicative noise from a fixed sequence: each true value lies
// within 3 standard errors (a 99 % interval for a correct estimate with
// 17 degrees of freedom; measured |z| 2.4, 2.2, 2.0, 0.03 for M0, alpha,
// m, r, which move together: correlations ~0.95), and the rms residual
// is near the noise level times sqrt((N - p) / N) = 0.018 (measured
// 0.015; 0.01..0.03 allows for one draw of 21 points).
TEST(SmallStrainFit, CoordinationLawNoisyWithinThreeStandardErrors) {
  Noise noise;
  const FitResult fit = fit_coordination_law(coordination_runs(&noise));
  ASSERT_TRUE(fit.ok) << fit.message;
  const double want[] = {kAlpha, kM0, kM, kR};
  for (int i = 0; i < 4; ++i) {
    const FitParameter& p = fit.parameters[i];
    EXPECT_GT(p.standard_error, 0.0) << p.name;
    EXPECT_LT(std::abs(p.value - want[i]), 3.0 * p.standard_error) << p.name;
  }
  EXPECT_GT(fit.rms_residual, 0.01);
  EXPECT_LT(fit.rms_residual, 0.03);
}

TEST(SmallStrainFit, VoidRatioLawNoisyWithinThreeStandardErrors) {
  Noise noise;
  const FitResult fit = fit_void_ratio_law(void_ratio_runs(&noise));
  ASSERT_TRUE(fit.ok) << fit.message;
  // As above; measured |z| 1.0, 1.1, 0.03, rms 0.0185.
  const double want[] = {kA, kSmallA, kN};
  for (int i = 0; i < 3; ++i) {
    const FitParameter& p = fit.parameters[i];
    EXPECT_GT(p.standard_error, 0.0) << p.name;
    EXPECT_LT(std::abs(p.value - want[i]), 3.0 * p.standard_error) << p.name;
  }
  EXPECT_GT(fit.rms_residual, 0.01);
  EXPECT_LT(fit.rms_residual, 0.03);
}

// The standard errors from the internal parameters and the delta method
// equal s^2 (J^T J)^-1 built directly from the analytic Jacobian of
// ln G0 in the natural parameters (the two agree to first order by
// construction). 1e-6 relative: rounding amplified by the conditioning of
// J^T J (measured 2e-13).
TEST(SmallStrainFit, StandardErrorsMatchNaturalParameterCovariance) {
  Noise noise;
  const std::vector<SmallStrainRun> runs = coordination_runs(&noise);
  const FitResult fit = fit_coordination_law(runs);
  ASSERT_TRUE(fit.ok) << fit.message;
  const double alpha = fit.parameters[0].value, m0 = fit.parameters[1].value;
  const double m = fit.parameters[2].value, r = fit.parameters[3].value;
  std::vector<std::vector<double>> jac;
  double ssr = 0.0;
  for (const SmallStrainRun& run : runs) {
    const double x = run.coordination - m0;
    const double res = std::log(alpha) + m * std::log(x) +
                       r * std::log(run.sigma0) - std::log(run.G0);
    ssr += res * res;
    jac.push_back({1.0 / alpha, -m / x, std::log(x), std::log(run.sigma0)});
  }
  const double s2 = ssr / (runs.size() - 4);
  const std::vector<double> inv = inverse_normal_matrix(jac);
  ASSERT_EQ(fit.covariance.size(), 16u);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double want = s2 * inv[i * 4 + j];
      EXPECT_NEAR(fit.covariance[i * 4 + j], want,
                  1e-6 * std::sqrt(s2 * inv[i * 5] * s2 * inv[j * 5]))
          << i << "," << j;
    }
    EXPECT_LT(relative_error(fit.parameters[i].standard_error,
                             std::sqrt(s2 * inv[i * 5])),
              1e-6)
        << fit.parameters[i].name;
  }
}

// One noisy draw only shows the errors are not far too small; over 200
// draws per law they must also be about the right size. Nominal coverage
// with 17 degrees of freedom is 67 % within 1 SE and 99 % within 3 SE.
// Bounds: [0.5, 0.8] is +-4 binomial SDs (0.033) around 0.67; >= 0.95
// allows for the linearisation near the bound on M0 (measured over 2000
// draws: 0.62-0.68 within 1 SE, 0.97-1.0 within 3 SE).
TEST(SmallStrainFit, StandardErrorsHaveNominalCoverage) {
  for (const bool coordination : {true, false}) {
    const std::vector<double> want =
        coordination ? std::vector<double>{kAlpha, kM0, kM, kR}
                     : std::vector<double>{kA, kSmallA, kN};
    std::vector<int> within1(want.size(), 0), within3(want.size(), 0);
    const int draws = 200;
    for (int seed = 1; seed <= draws; ++seed) {
      Noise noise(static_cast<std::uint32_t>(seed));
      const FitResult fit =
          coordination ? fit_coordination_law(coordination_runs(&noise))
                       : fit_void_ratio_law(void_ratio_runs(&noise));
      ASSERT_TRUE(fit.ok) << "seed " << seed << ": " << fit.message;
      for (size_t i = 0; i < want.size(); ++i) {
        const FitParameter& p = fit.parameters[i];
        const double z = std::abs(p.value - want[i]) / p.standard_error;
        within1[i] += z < 1.0;
        within3[i] += z < 3.0;
      }
    }
    for (size_t i = 0; i < want.size(); ++i) {
      const double f1 = static_cast<double>(within1[i]) / draws;
      const double f3 = static_cast<double>(within3[i]) / draws;
      EXPECT_GT(f1, 0.5) << (coordination ? "eq 6.11 " : "eq 6.12 ") << i;
      EXPECT_LT(f1, 0.8) << (coordination ? "eq 6.11 " : "eq 6.12 ") << i;
      EXPECT_GE(f3, 0.95) << (coordination ? "eq 6.11 " : "eq 6.12 ") << i;
    }
  }
}

TEST(SmallStrainFit, TooFewPoints) {
  std::vector<SmallStrainRun> runs = coordination_runs();
  runs.resize(4);  // 4 parameters need 5 runs
  const FitResult c = fit_coordination_law(runs);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.status, FitStatus::kTooFewPoints);
  EXPECT_NE(c.message.find("at least 5"), std::string::npos) << c.message;

  runs = void_ratio_runs();
  runs.resize(3);  // 3 parameters need 4 runs
  const FitResult v = fit_void_ratio_law(runs);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.status, FitStatus::kTooFewPoints);
  EXPECT_NE(v.message.find("at least 4"), std::string::npos) << v.message;
}

TEST(SmallStrainFit, BadValuesNameTheRun) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Case {
    int index;
    void (*spoil)(SmallStrainRun&);
    bool coordination;  // which law
  };
  const Case cases[] = {
      {2, [](SmallStrainRun& r) { r.G0 = kNan; }, true},
      {5, [](SmallStrainRun& r) { r.G0 = -1.0; }, false},
      {7, [](SmallStrainRun& r) { r.sigma0 = 0.0; }, true},
      {0, [](SmallStrainRun& r) { r.sigma0 = kInf; }, false},
      {11, [](SmallStrainRun& r) { r.coordination = kInf; }, true},
      {20, [](SmallStrainRun& r) { r.void_ratio = -0.1; }, false},
  };
  for (const Case& c : cases) {
    std::vector<SmallStrainRun> runs =
        c.coordination ? coordination_runs() : void_ratio_runs();
    c.spoil(runs[c.index]);
    const FitResult fit =
        c.coordination ? fit_coordination_law(runs) : fit_void_ratio_law(runs);
    EXPECT_FALSE(fit.ok);
    EXPECT_EQ(fit.status, FitStatus::kInvalidRun);
    EXPECT_EQ(fit.message.rfind("run " + std::to_string(c.index) + ":", 0), 0u)
        << fit.message;
  }
}

TEST(SmallStrainFit, UnidentifiableRunsAreRefused) {
  std::vector<SmallStrainRun> runs;
  for (const SmallStrainRun& r : coordination_runs()) {
    if (r.sigma0 == 1000.0) runs.push_back(r);  // one pressure: no r
  }
  FitResult fit = fit_coordination_law(runs);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kNotIdentifiable) << fit.message;

  // Mn tied to sigma0 (denser at higher pressure, one Mn per pressure):
  // passes the counts, but ln(Mn - M0) is then a function of the three
  // pressure levels and the Jacobian has rank 3 at any M0.
  runs.clear();
  Noise noise;
  const double mn_at[] = {3.0, 3.75, 4.5};
  for (int level = 0; level < 3; ++level) {
    for (int k = 0; k < 5; ++k) {
      const double s = kSigma[level], mn = mn_at[level];
      runs.push_back({coordination_law(mn, s) * noise.factor(), s, mn, 0.0});
    }
  }
  fit = fit_coordination_law(runs);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kNotIdentifiable) << fit.message;

  runs = void_ratio_runs();
  for (SmallStrainRun& r : runs) r.void_ratio = 0.2;  // one e: no a
  fit = fit_void_ratio_law(runs);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kNotIdentifiable) << fit.message;
}

// The cap ends the fit and says so; the last iterate is still reported.
TEST(SmallStrainFit, IterationCapReportsNonConvergence) {
  SmallStrainFitOptions o;
  o.max_iterations = 1;
  const FitResult fit = fit_coordination_law(coordination_runs(), o);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kIterationLimit);
  EXPECT_EQ(fit.iterations, 1);
  EXPECT_EQ(fit.parameters.size(), 4u);
  EXPECT_NE(fit.message.find("no convergence"), std::string::npos);
}

TEST(SmallStrainFit, InvalidOptions) {
  SmallStrainFitOptions o;
  o.max_iterations = 0;
  Invalid why;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("max_iterations"), std::string::npos);
  const FitResult fit = fit_void_ratio_law(void_ratio_runs(), o);
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kInvalidOptions);
}

}  // namespace
}  // namespace rampart::compare
