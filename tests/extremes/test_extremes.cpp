// Every model at the edges of its inputs (label `extremes`; the long
// versions are bench/extremes_long.sh). Each case ends with a finite
// answer inside the physical bounds stated with it, or stops with a clear
// message and the right exit code, leaving error.json and no summary.json;
// none crashes, hangs (ctest's timeout) or writes a truncated output.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "../compare/cli_helpers.hpp"

using namespace rampart_test;
using nlohmann::json;

namespace {

double rankine_kp(double phi_deg) {
  const double s = std::sin(phi_deg * M_PI / 180.0);
  return (1 + s) / (1 - s);
}

// Runs `args --out DIR --json`; for exit 0 returns the summary (and
// checks summary.json is complete JSON), otherwise checks the code is one
// of `codes`, the message names `names` and error.json is there without
// a summary.json. Returns null for a refused run.
json run_extreme(const std::string& name, const std::string& args,
                 std::vector<int> codes = {0}, const std::string& names = "") {
  const fs::path d = fresh_dir("extreme_" + name);
  const CliRun r = rampart(args + " --out " + d.string());
  EXPECT_TRUE(std::find(codes.begin(), codes.end(), r.code) != codes.end())
      << name << ": exit " << r.code << "\n"
      << r.out;
  if (r.code == 0) {
    EXPECT_TRUE(fs::exists(d / "summary.json")) << name;
    return fs::exists(d / "summary.json") ? read_json(d / "summary.json")
                                          : json();
  }
  EXPECT_TRUE(r.code == 1 || r.code == 2 || r.code == 3) << name << r.out;
  EXPECT_TRUE(fs::exists(d / "error.json")) << name;
  EXPECT_FALSE(fs::exists(d / "summary.json")) << name;
  if (!names.empty()) {
    EXPECT_NE(r.out.find(names), std::string::npos) << r.out;
  }
  return json();
}

}  // namespace

// Closed forms and characteristics for phi from 1 to 50 deg and delta
// from 0 to phi: Rankine exact, and for passive Rankine <= Powrie (the
// lower bound) <= Sokolovskii <= Coulomb; every K_a in (0, Rankine's]
// (wall friction lowers the active thrust), Rankine's K_a = 1/K_p.
TEST(Extremes, TheoryOverTheWholeFrictionRange) {
  for (double phi : {1.0, 5.0, 15.0, 30.0, 45.0, 50.0})
    for (double f : {0.0, 0.5, 1.0}) {
      const double delta = f * phi;
      const CliRun r = rampart("theory --phi " + std::to_string(phi) +
                               " --delta " + std::to_string(delta) + " --json");
      ASSERT_EQ(r.code, 0) << r.out;
      const json j = json::parse(r.out.substr(r.out.find('{')));
      const double kp = rankine_kp(phi);
      EXPECT_NEAR(j["rankine"]["Kp"].get<double>(), kp, 1e-9 * kp);
      EXPECT_NEAR(j["rankine"]["Ka"].get<double>(), 1 / kp, 1e-9);
      const double po = j["powrie"]["Kp"], so = j["sokolovskii"]["Kp"],
                   co = j["coulomb"]["Kp"];
      EXPECT_LE(kp, po * (1 + 1e-9)) << phi << " " << delta;
      EXPECT_LE(po, so * (1 + 1e-9)) << phi << " " << delta;
      EXPECT_LE(so, co * (1 + 1e-9)) << phi << " " << delta;
      for (const char* m : {"coulomb", "powrie", "sokolovskii"}) {
        const double ka = j[m]["Ka"];
        EXPECT_GT(ka, 0.0) << m;
        EXPECT_LE(ka, (1 / kp) * (1 + 1e-9)) << m << " " << phi << " " << delta;
      }
    }
  // delta > phi and phi outside (0, 90) are refused, naming the option.
  for (const char* bad : {"--phi 30 --delta 31", "--phi 0 --delta 0",
                          "--phi 90 --delta 10", "--phi 30 --delta -1"}) {
    const CliRun r = rampart(std::string("theory ") + bad);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.out;
  }
}

// The DLO of a wall at the friction extremes and at absurd scales: an
// upper bound, so never below the exact Rankine value for a smooth wall
// (1e-6), and within the discretisation's reach of it (3 % at 150
// nodes); K does not depend on the size of the wall or on gamma (1e-6);
// condition A with phi = delta = 50 deg has no mechanism (exit 3).
TEST(Extremes, DloAtTheFrictionAndScaleExtremes) {
  const std::string wall = "dlo wall --condition B --nodes 150 --json ";
  for (double phi : {1.0, 50.0})
    for (const char* mode : {"passive", "active"}) {
      const json s =
          run_extreme("dlo_phi" + std::to_string(static_cast<int>(phi)) + mode,
                      wall + "--phi " + std::to_string(phi) +
                          " --delta 0 --height 20 " + "--mode " + mode);
      ASSERT_TRUE(s.is_object());
      const double exact = std::string(mode) == "passive" ? rankine_kp(phi)
                                                          : 1 / rankine_kp(phi);
      const double K = s["K"];
      // Passive: the least upper bound on resistance is >= exact; active:
      // the largest thrust over mechanisms is <= exact.
      if (std::string(mode) == "passive")
        EXPECT_GE(K, exact * (1 - 1e-6)) << phi;
      else
        EXPECT_LE(K, exact * (1 + 1e-6)) << phi;
      EXPECT_NEAR(K / exact, 1.0, 0.03) << phi << " " << mode;
    }
  const json rough = run_extreme(
      "dlo_rough50", wall + "--phi 50 --delta 50 --height 20 --mode passive");
  ASSERT_TRUE(rough.is_object());
  EXPECT_TRUE(std::isfinite(rough["K"].get<double>()));
  EXPECT_GE(rough["K"].get<double>(), rankine_kp(50));
  (void)run_extreme("dlo_A_nomechanism",
                    "dlo wall --condition A --nodes 150 --phi 50 --delta 50 "
                    "--height 20 --mode passive",
                    {3}, "mechanism");

  // Scale and weight invariance.
  const std::string base = wall + "--phi 30 --delta 20 --mode passive ";
  const double k20 =
      run_extreme("dlo_h20", base + "--height 20")["K"].get<double>();
  for (const std::string& v : {std::string("--height 0.01 --raise 0.0025"),
                               std::string("--height 1000 --raise 250"),
                               std::string("--height 20 --gamma 1"),
                               std::string("--height 20 --gamma 1e7")}) {
    const json s = run_extreme("dlo_scale", base + v);
    ASSERT_TRUE(s.is_object()) << v;
    EXPECT_NEAR(s["K"].get<double>() / k20, 1.0, 1e-6) << v;
  }
  // The smallest lattice still bounds from above; a nonsense count is
  // refused.
  const json tiny = run_extreme("dlo_4nodes",
                                "dlo wall --condition B --nodes 4 --phi 30 "
                                "--delta 0 --height 20 --mode passive --json");
  if (tiny.is_object()) {
    EXPECT_GE(tiny["K"].get<double>(), 3.0 * (1 - 1e-6));
  }
  (void)run_extreme("dlo_3nodes",
                    "dlo wall --condition B --nodes 3 --phi 30 --delta 0 "
                    "--height 20 --mode passive",
                    {2}, "nodes");
}
