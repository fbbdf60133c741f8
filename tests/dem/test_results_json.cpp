// The JSON of the scenes' results (summary.json's part of them): values
// that cannot be measured are null, G0 only for the small-strain
// protocol, the 64-bit state hash as a decimal string, and the stop rule
// with its settings only when a rule stops the wall.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "rampart/dem/biaxial_scene.hpp"
#include "rampart/dem/wall_scene.hpp"

namespace rampart::dem {
namespace {

TEST(ResultsJson, WallSummaryWritesAnUnmeasuredKAsNull) {
  WallSummary s;
  s.K_at_half_percent = NAN;
  EXPECT_TRUE(nlohmann::json(s).at("K_at_0.5pct").is_null());
  s.K_at_half_percent = 1.25;
  EXPECT_EQ(nlohmann::json(s).at("K_at_0.5pct").get<double>(), 1.25);
}

TEST(ResultsJson, WallResultCarriesTheHashAsADecimalString) {
  WallResult r;
  r.final_hash = 0xfedcba9876543210ull;
  r.status.kind = Termination::kStepLimit;
  const nlohmann::json j = r;
  EXPECT_EQ(j.at("state_hash").get<std::string>(), "18364758544493064720");
  EXPECT_EQ(j.at("termination").get<std::string>(),
            termination_name(Termination::kStepLimit));
  EXPECT_TRUE(j.contains("K_peak"));
}

TEST(ResultsJson, StopNamesItsSettingsOnlyForTheSettleRule) {
  WallSceneOptions::Stop stop;
  WallSummary s;
  s.settled = true;
  s.d_over_h_final = 0.3;
  EXPECT_EQ(stop_json(stop, s), nlohmann::json({{"rule", "travel"}}));
  stop.when_settled = true;
  const nlohmann::json j = stop_json(stop, s);
  EXPECT_EQ(j.at("rule").get<std::string>(), "settled");
  EXPECT_TRUE(j.at("settled").get<bool>());
  EXPECT_EQ(j.at("d_over_H_stopped").get<double>(), 0.3);
  EXPECT_EQ(j.at("window_d_over_H").get<double>(), stop.window);
}

TEST(ResultsJson, BiaxialSummaryWritesG0ForTheSmallStrainProtocolOnly) {
  BiaxialSummary s;
  s.G0 = 2.5e6;
  EXPECT_TRUE(nlohmann::json(s).at("G0").is_null());
  s.small_strain = true;
  EXPECT_EQ(nlohmann::json(s).at("G0").get<double>(), 2.5e6);
}

TEST(ResultsJson, SnapshotsKeepUnmeasuredCellsNull) {
  WallSnapshot s;
  s.void_ratio.nx = 2;
  s.void_ratio.ny = 1;
  s.void_ratio.e = {0.2, NAN};
  const nlohmann::json doc = wall_snapshots_json({s});
  EXPECT_EQ(doc.at("format").get<std::string>(), "rampart.wall-snapshots");
  const nlohmann::json& e =
      doc.at("snapshots").at(0).at("void_ratio_grid").at("e");
  EXPECT_EQ(e.at(0).get<double>(), 0.2);
  EXPECT_TRUE(e.at(1).is_null());
}

}  // namespace
}  // namespace rampart::dem
