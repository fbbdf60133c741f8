// Eurocode 7 factored strength and design coefficients, and the seed
// confidence interval, against hand-computed and tabulated values.
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/compare/core/statistics.hpp"
#include "rampart/theory/design_check.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::compare {
namespace {

TEST(DesignCheck, FactoredFrictionAngleOfM2) {
  // EN 1997-1 M2: tan phi'_d = tan phi'_k / 1.25; phi_k = 35 deg gives
  // atan(0.700208 / 1.25) = 29.256 deg.
  const double expected =
      std::atan(std::tan(35.0 * M_PI / 180.0) / 1.25) * 180.0 / M_PI;
  EXPECT_NEAR(theory::design_friction_deg(35.0, 1.25), expected, 1e-12);
  EXPECT_NEAR(theory::design_friction_deg(35.0, 1.25), 29.256, 5e-4);
  EXPECT_DOUBLE_EQ(theory::design_friction_deg(35.0, 1.0), 35.0);
}

TEST(DesignCheck, CombinationsFactorStrengthAndPickTheGoverningOne) {
  // phi_k = 35, phi_cv = 30, precast wall (k = 2/3).
  const auto rows = theory::design_passive_coefficients(35.0, 30.0, 2.0 / 3.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].combination, "DA1-C1");
  EXPECT_DOUBLE_EQ(rows[0].phi_d, 35.0);
  EXPECT_NEAR(rows[0].delta_d, 20.0, 1e-12);  // 2/3 x 30
  EXPECT_NEAR(rows[1].phi_d, theory::design_friction_deg(35.0, 1.25), 1e-12);
  EXPECT_NEAR(rows[1].delta_d,
              2.0 / 3.0 * theory::design_friction_deg(30.0, 1.25), 1e-12);
  EXPECT_NEAR(rows[0].powrie, theory::powrie(35.0, 20.0).Kp, 1e-12);
  for (const theory::DesignKp& d : rows) {
    EXPECT_LE(d.powrie, d.sokolovskii);  // lower bound below the slip lines
    EXPECT_LE(d.sokolovskii, d.coulomb);
  }
  // C1: K_p(35, 20) / 1.35 against C2: K_p(29.26, 16.53) / 1.0; for the
  // slip-line values 6.61 / 1.35 = 4.90 > 4.4, so C2 governs.
  EXPECT_EQ(theory::governing_combination(rows, "sokolovskii"), 1);
  EXPECT_THROW(theory::governing_combination(rows, "magic"),
               std::invalid_argument);
  // Cast in situ: delta_d = phi_cv,d, capped at phi_d.
  const auto cast = theory::design_passive_coefficients(35.0, 30.0, 1.0);
  EXPECT_NEAR(cast[1].delta_d, theory::design_friction_deg(30.0, 1.25), 1e-12);
}

TEST(Statistics, StudentIntervalOfAKnownSample) {
  // Tabulated two-sided 95 % quantiles of Student's t.
  EXPECT_NEAR(student_t_quantile(0.95, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.95, 2), 4.30265, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.95, 4), 2.77645, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.95, 30), 2.04227, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.99, 10), 3.16927, 1e-5);
  EXPECT_TRUE(std::isnan(student_t_quantile(0.95, 0)));
  // {1, 2, 3, 4, 5}: mean 3, s = sqrt(2.5), half-width 2.77645 s / sqrt 5.
  const MeanInterval m = mean_interval({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-14);
  EXPECT_NEAR(m.half_width, 2.77645 * std::sqrt(2.5) / std::sqrt(5.0), 1e-5);
  EXPECT_NEAR(m.low(), 3.0 - 1.96324, 1e-5);
  const MeanInterval one = mean_interval({4.2});
  EXPECT_DOUBLE_EQ(one.mean, 4.2);
  EXPECT_TRUE(std::isnan(one.half_width));
}

}  // namespace
}  // namespace rampart::compare
