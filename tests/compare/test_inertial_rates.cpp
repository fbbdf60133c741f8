// Loading rates given as a target inertial number (Li 2020, eq 5.2): the
// conversion against hand calculations at the source's own protocol, the
// precedence of a speed and an inertial number given together, refusals,
// and the scenes' own measured I against the target.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/case/inertial_rates.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

using namespace rampart_test;

const std::string kWall = "[scene]\nkind = \"wall\"\n";
const std::string kBiaxial = "[scene]\nkind = \"biaxial\"\n";

std::string error_key(const std::string& text,
                      const std::vector<std::string>& overrides) {
  try {
    load_case_string(text, overrides);
  } catch (const InputError& e) {
    return e.key() + ": " + e.what();
  }
  return "no error";
}

// The source's wall (Li 2020, ch. 7): H0 = 20 sizes of 1 m, g = 0.1 m/s2,
// v = 0.006 m/s, so gamma_dot = 3e-4 /s and sqrt(p / rho) = sqrt(g H0 / 2)
// = 1 m/s: I = 3e-4 exactly, and a target of 3e-4 gives its speed back.
TEST(InertialRates, TheSourcesWallSpeedIsItsInertialNumber) {
  const Case c = load_case_string(kWall, {"wall.inertial_number=3e-4"});
  EXPECT_NEAR(c.get_double("wall.velocity"), 0.006, 1e-15);
  // Twice as tall: gamma_dot halves and sqrt(p) grows by sqrt 2, so the
  // same I takes 2^1.5 times the speed.
  const Case tall = load_case_string(
      kWall, {"wall.inertial_number=3e-4", "wall.height_particles=40"});
  EXPECT_NEAR(tall.get_double("wall.velocity"), 0.006 * std::pow(2.0, 1.5),
              1e-15);
}

// The source's strength test (Li 2020, ch. 5): a ratio-40 sample (H = 80
// d) at 1 kPa, rho_s = 2660 kg/m3: v = 0.005 m/s is I = 0.005 / 80 /
// sqrt(1000 / 2660) = 1.0194e-4 when shearing starts.
TEST(InertialRates, TheSourcesBiaxialSpeedIsItsInertialNumber) {
  const double I = 0.005 / 80.0 / std::sqrt(1000.0 / 2660.0);
  EXPECT_NEAR(I, 1.0194e-4, 1e-8);
  std::ostringstream set;
  set.precision(17);
  set << "biaxial.inertial_number=" << I;
  const Case c = load_case_string(kBiaxial, {set.str()});
  EXPECT_NEAR(c.get_double("biaxial.platen_velocity"), 0.005, 1e-15);
  // The particle size cancels: the same ratio at 0.1 m takes the same speed.
  const Case small = load_case_string(
      kBiaxial, {set.str(), "particles.size=0.1", "particles.size_max=0.1"});
  EXPECT_NEAR(small.get_double("biaxial.platen_velocity"), 0.005, 1e-15);
}

TEST(InertialRates, AnOverrideWinsOverTheFileAsPresetsDo) {
  // --set speed over the file's inertial number: the speed, I dropped.
  const Case a = load_case_string(kWall + "[wall]\ninertial_number = 1e-3\n",
                                  {"wall.velocity=0.004"});
  EXPECT_EQ(a.get_double("wall.velocity"), 0.004);
  EXPECT_EQ(a.get_double("wall.inertial_number"), 0.0);
  // --set inertial number over the file's speed: the converted speed.
  const Case b = load_case_string(kWall + "[wall]\nvelocity = 0.004\n",
                                  {"wall.inertial_number=1e-3"});
  EXPECT_NEAR(b.get_double("wall.velocity"), 0.02, 1e-15);
  // Side by side and disagreeing: refused under the speed's key.
  const std::string both = error_key(
      kWall + "[wall]\nvelocity = 0.004\ninertial_number = 1e-3\n", {});
  EXPECT_EQ(both.rfind("wall.velocity: ", 0), 0u) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  EXPECT_EQ(
      error_key(kWall, {"wall.velocity=0.004", "wall.inertial_number=1e-3"})
          .rfind("wall.velocity: ", 0),
      0u);
}

TEST(InertialRates, TheResolvedCaseLoadsBackToTheSameSpeed) {
  const Case c = load_case_string(
      kWall, {"wall.inertial_number=7e-4", "wall.height_particles=13"});
  const Case again = load_case_string(c.to_toml(), {});
  EXPECT_EQ(again.get_double("wall.velocity"), c.get_double("wall.velocity"));
  EXPECT_EQ(again.get_double("wall.inertial_number"), 7e-4);
}

TEST(InertialRates, ASpeedOutsideItsBoundsIsRefusedUnderTheInertialNumber) {
  // I = 0.01 on the source's wall is 0.2 m/s, above the 0.1 m/s cap.
  const std::string e = error_key(kWall, {"wall.inertial_number=0.01"});
  EXPECT_EQ(e.rfind("wall.inertial_number: ", 0), 0u) << e;
  EXPECT_NE(e.find("0.2 m/s"), std::string::npos) << e;
  // A bad size is blamed on the size, not on the inertial number.
  const std::string size =
      error_key(kWall, {"wall.inertial_number=0.01", "particles.size=1000",
                        "particles.size_max=1000"});
  EXPECT_EQ(size.rfind("particles.size: ", 0), 0u) << size;
  EXPECT_EQ(error_key(kBiaxial, {"biaxial.inertial_number=-1"})
                .rfind("biaxial.inertial_number: ", 0),
            0u);
}

// The scenes set the speed from the target on the sample they made (the
// wall on its deposited H0, the biaxial test on its confined height) and
// measure I on every row: the wall's first row is the target to rounding;
// the biaxial test's first shearing row differs only by its mean stress
// against the confining pressure (sqrt of their ratio; the servo holds it
// within 1 %, the membranes theirs within a few).
TEST(InertialRates, TheScenesMeasureTheTargetTheyWereGiven) {
  const std::string src = std::string(RAMPART_SOURCE_DIR) + "/cases/";
  const fs::path wall = fresh_dir("inertial_wall");
  const CliRun w = rampart_test::rampart(
      "dem wall --case " + src +
      "wall.toml --set wall.height_particles=6 --set wall.width_ratio=2.5 "
      "--set wall.travel_dH=0.05 --set wall.inertial_number=1e-3 --out " +
      wall.string());
  ASSERT_EQ(w.code, 0) << w.out;
  EXPECT_NE(w.out.find("rampart: wall speed about"), std::string::npos)
      << w.out;
  const auto ws = read_json(wall / "summary.json");
  const auto& rate = ws["loading_rate"];
  EXPECT_EQ(rate["from"], "wall.inertial_number");
  EXPECT_EQ(rate["inertial_number_target"].get<double>(), 1e-3);
  EXPECT_NEAR(ws["inertial_number"].get<double>(), 1e-3, 1e-15);
  // The speed used is eq 5.2 inverted on the deposited H0 and d; the
  // nominal estimate (H0 = 6 sizes of 1 m) differs from it by
  // (H0 / 6 m)^1.5 x (1 m / d).
  const double H0 = ws["H0"].get<double>(),
               d = ws["particle_size"].get<double>();
  EXPECT_NEAR(rate["speed"].get<double>(),
              1e-3 * H0 * std::sqrt(0.1 * H0 / 2) / d, 1e-15);
  EXPECT_EQ(rate["speed"].get<double>(), ws["wall_speed"].get<double>());
  EXPECT_NEAR(
      rate["speed"].get<double>() / rate["speed_estimate"].get<double>(),
      std::pow(H0 / 6.0, 1.5) / d, 1e-9);
  const fs::path bx = fresh_dir("inertial_biaxial");
  const CliRun b = rampart_test::rampart(
      "dem biaxial --case " + src +
      "biaxial.toml --set biaxial.width_particles=10 --set "
      "biaxial.axial_strain_limit=0.02 --set biaxial.inertial_number=2e-4 "
      "--out " +
      bx.string());
  ASSERT_EQ(b.code, 0) << b.out;
  const auto bs = read_json(bx / "summary.json");
  EXPECT_NEAR(bs["loading_rate"]["speed_estimate"].get<double>(),
              2.0 * 10 * 2e-4 * std::sqrt(1000.0 / 2660.0), 1e-15);
  // The first shearing row: its mean stress is the confining pressure
  // within the servo's tolerance and its height the confined sample's.
  std::ifstream csv(bx / "series.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  auto fields = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  const std::vector<std::string> names = fields(header), values = fields(first);
  double I0 = NAN;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == "inertial_number [-]") I0 = std::stod(values[i]);
  EXPECT_NEAR(I0 / 2e-4, 1.0, 0.03) << first;
}

}  // namespace
}  // namespace rampart::compare
