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
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].factors.name, "DA1-C1");
  EXPECT_EQ(rows[2].factors.name, "DA2");
  EXPECT_EQ(rows[3].factors.name, "DA3");
  // DA2 has DA1-C1's strengths (M1), DA3 DA1-C2's (M2).
  EXPECT_EQ(rows[2].phi_d, rows[0].phi_d);
  EXPECT_EQ(rows[3].delta_d, rows[1].delta_d);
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
  // Per unit of factored action K_p,d / (gamma_G gamma_R;e): C1 K_p(35,
  // 20) / 1.35, C2 K_p(29.26, 16.53) / 1.0, DA2 K_p(35, 20) / (1.35 x 1.4),
  // DA3 K_p(29.26, 16.53) / 1.35; for the slip-line values 6.61 / 1.35 =
  // 4.90, 4.4, 6.61 / 1.89 = 3.50 and 4.4 / 1.35 = 3.26: DA3 governs.
  EXPECT_EQ(theory::governing_combination(rows, "sokolovskii"), 3);
  EXPECT_THROW(theory::governing_combination(rows, "magic"),
               std::invalid_argument);
  // Cast in situ: delta_d = phi_cv,d, capped at phi_d.
  const auto cast = theory::design_passive_coefficients(35.0, 30.0, 1.0);
  EXPECT_NEAR(cast[1].delta_d, theory::design_friction_deg(30.0, 1.25), 1e-12);
}

// The design forces by hand for phi_k = 35, phi_cv = 30, a precast wall,
// H = 5 m, gamma = 18 kN/m3, q = 10 kPa and G_k = 600 kN/m. Rankine in
// DA1-C2: tan phi_d = 0.700208 / 1.25 = 0.560166, sin phi_d = 0.560166 /
// sqrt(1.313786) = 0.488714, K_p,d = 1.488714 / 0.511286 = 2.9117; R_d =
// 2.9117 (18 x 25 / 2 + 10 x 5) = 2.9117 x 275 = 800.7 kN/m; its line of
// action (225 x 5/3 + 50 x 2.5) / 275 = 1.818 m above the toe; E_d = 1.0 x
// 600, utilisation 74.9 %. In DA2 (phi_d = 35, sin = 0.573576, K_p =
// 3.6902, R_d = 3.6902 x 275 / 1.4 = 724.9 kN/m, E_d = 1.35 x 600 = 810)
// the utilisation is 111.7 %, and DA2 governs.
TEST(DesignCheck, ForcesLeverArmAndUtilisationByHand) {
  const auto rows = theory::design_passive_coefficients(35.0, 30.0, 2.0 / 3.0);
  const theory::DesignGeometry g{5.0, 18.0, 10.0};
  const theory::DesignAction a{600.0, 0.0};
  const theory::PassiveForce c2 = theory::design_passive_force(
      rows[1].rankine, g, rows[1].factors.gamma_Re);
  EXPECT_NEAR(rows[1].rankine, 2.9117, 1e-4);
  EXPECT_NEAR(c2.force, 800.7, 0.1);
  EXPECT_NEAR(c2.lever_arm, 1.8182, 1e-4);
  EXPECT_NEAR(theory::design_effect(a, rows[1].factors) / c2.force, 0.749,
              1e-3);
  const theory::PassiveForce da2 = theory::design_passive_force(
      rows[2].rankine, g, rows[2].factors.gamma_Re);
  EXPECT_NEAR(da2.force, 724.9, 0.1);
  EXPECT_NEAR(theory::design_effect(a, rows[2].factors), 810.0, 1e-9);
  EXPECT_NEAR(810.0 / da2.force, 1.117, 1e-3);
  EXPECT_EQ(theory::governing_by_utilisation(rows, "rankine", g, a), 2);
  // A variable action takes gamma_Q: 1.5 in A1, 1.3 in A2.
  const theory::DesignAction q{0.0, 100.0};
  EXPECT_DOUBLE_EQ(theory::design_effect(q, rows[0].factors), 150.0);
  EXPECT_DOUBLE_EQ(theory::design_effect(q, rows[1].factors), 130.0);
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
