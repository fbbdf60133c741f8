// The run-time model (rampart/compare/core/run_time_model.hpp): its
// deposition steps against a hand calculation, its stages adding up to
// the plan's prediction, and its step counts against a run's own stages.
// The seconds themselves are machine-dependent and measured, not tested
// (docs/benchmarks.md, "Run-time model").
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_helpers.hpp"
#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/run_time_model.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"

namespace rampart::compare {
namespace {

// 400 particles of 1 m in a 20 m box: the column reaches 10 + 400 pi / 4
// / (0.4 x 20) = 49.27 m, a free fall of sqrt(2 x 49.27 / 0.1) = 31.39 s
// = 1883.5 steps of 1/60 s, and settling adds half of it.
TEST(RunTimeModel, DepositionIsTheFreeFallAndHalfAgain) {
  const double top = 10.0 + 400 * std::numbers::pi / 4 / (0.4 * 20);
  const double fall = std::sqrt(2 * top / 0.1) * 60;
  EXPECT_NEAR(fall, 1883.5, 0.1);
  EXPECT_EQ(deposition_steps(400, 1.0, 20, 0.1, 1.0 / 60,
                             dem::DepositionRest::kSpeed),
            std::ceil(1.5 * fall));
  // The height rule's settling is a quarter of the fall.
  EXPECT_EQ(deposition_steps(400, 1.0, 20, 0.1, 1.0 / 60,
                             dem::DepositionRest::kHeight),
            std::ceil(1.25 * fall));
}

TEST(RunTimeModel, ThePlansPredictionIsItsStagesSum) {
  const Case c = load_case_string("[scene]\nkind = \"wall\"\n",
                                  {"wall.height_particles=8"});
  const ScenePlan plan = plan_dem_wall_job(c);
  const double predicted = plan.cost_of("predicted_seconds");
  // deposit + ramp + motion, each steps x particles x the shape's cost.
  const double n = plan.cost_of("particles");
  const double d = 1.0, W = 4 * 8 * d;
  const double expected =
      1e-6 * n *
      (deposition_steps(n, d, W, 0.1, 0.0166667, dem::DepositionRest::kSpeed) *
           us_per_particle_step("dodecagon", true, n) +
       (300 + plan.cost_of("motion_steps")) *
           us_per_particle_step("dodecagon", false, n));
  EXPECT_NEAR(predicted, expected, 1e-9 * expected);
  EXPECT_GT(us_per_particle_step("dodecagon", false, n),
            us_per_particle_step("disc", false, n));
  // Growing with the assembly (Box2D's per-step island build).
  EXPECT_GT(us_per_particle_step("dodecagon", false, 4000),
            us_per_particle_step("dodecagon", false, 1000));
}

// A quick wall: the plan's motion steps are the run's within 6 %, its
// deposition within the model's stated spread (settling took 0.24 to 0.75
// of the free fall on the calibration runs: within 30 % of 1.5), and the
// run printed the prediction before it started.
TEST(RunTimeModel, AQuickWallsStagesTakeThePredictedSteps) {
  const std::filesystem::path out = rampart_test::fresh_dir("run_time_wall");
  const std::string args =
      "dem wall --case " + std::string(RAMPART_SOURCE_DIR) +
      "/cases/wall.toml --set wall.height_particles=6 --set "
      "wall.width_ratio=2.5 --set wall.travel_dH=0.05 --out " +
      out.string();
  const rampart_test::CliRun r = rampart_test::rampart(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rampart: wall (seed 1, tan dw 0.00) run time "
                       "predicted about"),
            std::string::npos)
      << r.out;
  const nlohmann::json s = rampart_test::read_json(out / "summary.json");
  const Case c = load_case_file(out / "case.resolved.toml", {});
  const ScenePlan plan = plan_dem_wall_job(c);
  long deposit = 0, motion = 0;
  for (const auto& st : s["stages"]) {
    if (st["stage"] == "deposit") deposit = st["steps"].get<long>();
    if (st["stage"] == "motion") motion = st["steps"].get<long>();
  }
  // The scene sizes W on its shapes' mean bounding diameter, which for the
  // random dodecagon family is a few per cent above the nominal size the
  // plan uses (measured 4 %): within 6 %.
  EXPECT_NEAR(static_cast<double>(motion) / plan.cost_of("motion_steps"), 1.0,
              0.06);
  const double W = s["W"].get<double>();
  const double predicted =
      deposition_steps(plan.cost_of("particles"), 1.0, W, 0.1,
                       c.get_double("dem.dt"), dem::DepositionRest::kSpeed);
  EXPECT_NEAR(static_cast<double>(deposit) / predicted, 1.0, 0.3)
      << deposit << " steps against " << predicted;
}

}  // namespace
}  // namespace rampart::compare
