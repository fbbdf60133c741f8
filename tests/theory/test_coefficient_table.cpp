// The coefficient table of `rampart theory` against exact values: Rankine's
// closed form, the hand-computed Coulomb and Powrie/Lancellotta values of
// phi = 30, delta = 20 deg, Sokolovskii's net equal to Rankine for a smooth
// wall and between the bounds for a rough one; refused inputs name the
// field.
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/theory/coefficient_table.hpp"

namespace rampart::theory {
namespace {

CoefficientTable table(double phi, double delta,
                       CharacteristicsOptions net = {}) {
  CoefficientTableOptions o;
  o.phi = phi;
  o.delta = delta;
  o.net = net;
  return coefficient_table(o);
}

TEST(CoefficientTable, SmoothWallIsRankineInEveryTheory) {
  const CoefficientTable t = table(30, 0);
  ASSERT_TRUE(t.status.ok()) << t.status.message;
  // (1 + sin 30) / (1 - sin 30) = 3 exactly.
  EXPECT_NEAR(t.rankine.Kp, 3.0, 1e-14);
  EXPECT_NEAR(t.rankine.Ka, 1.0 / 3.0, 1e-14);
  for (const EarthPressure& k : {t.coulomb, t.powrie}) {
    EXPECT_NEAR(k.Kp, 3.0, 1e-12);
    EXPECT_NEAR(k.Ka, 1.0 / 3.0, 1e-12);
  }
  EXPECT_NEAR(t.sokolovskii.Kp / 3.0, 1.0, 1e-6);
  EXPECT_NEAR(t.sokolovskii.Ka * 3.0, 1.0, 1e-6);
  EXPECT_LT(t.Kp_change_on_refinement, 1e-6);
  EXPECT_LT(t.Ka_change_on_refinement, 1e-6);
}

TEST(CoefficientTable, RoughWallMatchesTheHandValuesAndTheBounds) {
  const CoefficientTable t = table(30, 20);
  ASSERT_TRUE(t.status.ok()) << t.status.message;
  const double s = std::sin(30 * M_PI / 180);
  EXPECT_NEAR(t.rankine.Kp, (1 + s) / (1 - s), 1e-14);
  // By hand (5 significant figures): Coulomb sqrt(sin 50 sin 30 / cos 20)
  // = 0.63844, Kp = 0.75 / 0.36156^2 = 5.7372, Ka = 0.75 / 1.63844^2 =
  // 0.27938; Powrie Delta = asin(sin 20 / sin 30) = 43.160 deg, Kp =
  // 4.6328, Ka = 0.28522.
  EXPECT_NEAR(t.coulomb.Kp / 5.7372, 1.0, 2e-5);
  EXPECT_NEAR(t.coulomb.Ka / 0.27938, 1.0, 2e-5);
  EXPECT_NEAR(t.powrie.Kp / 4.6328, 1.0, 2e-5);
  EXPECT_NEAR(t.powrie.Ka / 0.28522, 1.0, 2e-5);
  // The slip-line value lies between the static bound and Coulomb's
  // kinematic one, and is the net's own value at the table's resolution.
  EXPECT_GE(t.sokolovskii.Kp, t.powrie.Kp);
  EXPECT_LE(t.sokolovskii.Kp, t.coulomb.Kp);
  EXPECT_LE(t.sokolovskii.Ka, t.powrie.Ka);
  EXPECT_EQ(t.sokolovskii.Kp, sokolovskii(30, 20, true).K);
  EXPECT_EQ(t.sokolovskii.Ka, sokolovskii(30, 20, false).K);
  EXPECT_GT(t.Kp_change_on_refinement, 0.0);
  EXPECT_LT(t.Kp_change_on_refinement, 1e-4);
  EXPECT_LT(t.Ka_change_on_refinement, 1e-4);
}

TEST(CoefficientTable, JsonHoldsEveryPrintedValue) {
  const CoefficientTable t = table(30, 20, {100, 50});
  ASSERT_TRUE(t.status.ok());
  const nlohmann::json j = coefficient_table_json(t);
  EXPECT_EQ(j["phi"], 30.0);
  EXPECT_EQ(j["delta"], 20.0);
  EXPECT_EQ(j["component"], "normal");
  EXPECT_EQ(j["rankine"]["Kp"], t.rankine.Kp);
  EXPECT_EQ(j["coulomb"]["Ka"], t.coulomb.Ka);
  EXPECT_EQ(j["powrie"]["Kp"], t.powrie.Kp);
  EXPECT_EQ(j["sokolovskii"]["Kp"], t.sokolovskii.Kp);
  EXPECT_EQ(j["sokolovskii"]["Ka"], t.sokolovskii.Ka);
  EXPECT_EQ(j["sokolovskii"]["surface_points"], 100);
  EXPECT_EQ(j["sokolovskii"]["fan_lines"], 50);
  EXPECT_EQ(j["sokolovskii"]["Kp_change_on_refinement"],
            t.Kp_change_on_refinement);
  EXPECT_EQ(j["sokolovskii"]["Ka_change_on_refinement"],
            t.Ka_change_on_refinement);
}

TEST(CoefficientTable, RefusedInputNamesTheField) {
  struct Bad {
    double phi, delta;
    CharacteristicsOptions net;
    const char* field;
    const char* message;
  };
  for (const Bad& b : {
           Bad{0, 0, {}, "phi", "phi = 0.000000: must be in (0, 90) deg"},
           Bad{90, 10, {}, "phi", "phi = 90.000000: must be in (0, 90) deg"},
           Bad{30,
               31,
               {},
               "delta",
               "delta = 31.000000: must be in [0, phi] deg (phi = "
               "30.000000)"},
           Bad{30,
               -1,
               {},
               "delta",
               "delta = -1.000000: must be in [0, phi] deg (phi = "
               "30.000000)"},
           Bad{30,
               10,
               {1, 10},
               "surface_points",
               "surface_points = 1: must be >= 2"},
           Bad{30, 10, {2, 0}, "fan_lines", "fan_lines = 0: must be >= 1"},
       }) {
    const CoefficientTable t = table(b.phi, b.delta, b.net);
    EXPECT_EQ(t.status.kind, CoefficientTableStatus::Kind::kInvalidInput)
        << b.message;
    EXPECT_EQ(t.status.invalid.field, b.field);
    EXPECT_EQ(t.status.invalid.message(), b.message);
  }
  Invalid why;
  EXPECT_TRUE(valid_friction_angles(30, 30, &why));
  EXPECT_TRUE(CharacteristicsOptions{}.validate(&why));
  EXPECT_FALSE(valid_friction_angles(30, 31));  // no reason asked for
}

}  // namespace
}  // namespace rampart::theory
