// A summary never carries a NaN or an infinity as null: the check every
// job runs before writing summary.json fails the run (exit 3) naming the
// number's path, while a number absent by design is an explicit null with
// its reason; and the progress line ends for any fraction (a travel of
// 1e-300 once looped in it forever).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "jobs/scene_groups.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/statistics.hpp"

using namespace rampart::compare;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The check's message for `summary`, or "" when it passes.
std::string refusal(const json& summary) {
  try {
    require_finite_summary(summary);
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), ExitCode::kSolveFailed) << e.what();
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FiniteSummary, ANonFiniteNumberFailsTheRunNamingItsPath) {
  EXPECT_EQ(refusal({{"K", 1.5}, {"blocks", nullptr}, {"n", 3}}), "");
  EXPECT_NE(refusal({{"dem", {{"K_peak", {{"mean", kNaN}}}}}})
                .find("dem.K_peak.mean = nan"),
            std::string::npos);
  EXPECT_NE(refusal({{"rows", {1.0, kInf}}}).find("rows[1] = inf"),
            std::string::npos);
  EXPECT_NE(refusal({{"comparison", {{{"K", -kInf}}}}}).find("comparison[0].K"),
            std::string::npos);
}

TEST(FiniteSummary, AnAbsentNumberIsNullWithItsReason) {
  json j = json::object();
  set_result(j, "K_at_0.5pct", kNaN, true, "the wall stopped at d/H = 0.003");
  EXPECT_TRUE(j["K_at_0.5pct"].is_null());
  EXPECT_EQ(j["K_at_0.5pct_null_reason"], "the wall stopped at d/H = 0.003");
  EXPECT_EQ(refusal(j), "");
  // Not absent: the value is written as it is, and a NaN fails.
  json k = json::object();
  set_result(k, "K_at_0.5pct", 2.5, false, "unused");
  EXPECT_EQ(k, json({{"K_at_0.5pct", 2.5}}));
  set_result(k, "K_at_0.5pct", kNaN, false, "unused");
  EXPECT_NE(refusal(k).find("K_at_0.5pct = nan"), std::string::npos);
}

// An interval's nulls are those n explains; a NaN among the seeds is kept
// for the check to refuse.
TEST(FiniteSummary, IntervalsAreNullOnlyWhereTheirCountSaysWhy) {
  const json none = interval_json(mean_interval({}));
  EXPECT_TRUE(none["mean"].is_null());
  EXPECT_EQ(none["n"], 0);
  const json one = interval_json(mean_interval({2.0}));
  EXPECT_EQ(one["mean"], 2.0);
  EXPECT_TRUE(one["sd"].is_null());
  EXPECT_TRUE(one["ci95_low"].is_null());
  EXPECT_EQ(refusal(one), "");
  const json bad = interval_json(mean_interval({2.0, 3.0, kNaN}));
  EXPECT_NE(refusal({{"K_peak", bad}}).find("K_peak.ci95_high = nan"),
            std::string::npos);
}

TEST(FiniteSummary, TheProgressLineEndsForAnyFraction) {
  testing::internal::CaptureStderr();  // not a terminal: the plain lines
  {
    ProgressLine line("wall");
    line.start();
    for (const double f : {0.05, kInf, kNaN, 1e300, -kInf}) line(f, 10, "x");
  }
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("rampart: wall 100 %"), std::string::npos) << out;
}
