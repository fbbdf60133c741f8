// The stop-when-settled rule (k_settled) on synthetic K - d/H curves
// whose settling point follows from the curve itself: a constant K, a
// peak relaxing exponentially to a plateau, a K that keeps swinging, an
// active dip, and rows too sparse for the windows.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "rampart/dem/wall_measurements.hpp"

namespace rampart::dem {
namespace {

// Rows every `step` d/H from step to `end`, K_mean = k(d/H).
std::vector<WallRow> rows_of(const std::function<double(double)>& k,
                             double step, double end) {
  std::vector<WallRow> rows(1);  // the d = 0 row the scene records first
  for (int i = 1; i * step <= end + 1e-12; ++i) {
    WallRow r;
    r.d_over_h = i * step;
    r.K_mean = k(r.d_over_h);
    rows.push_back(r);
  }
  return rows;
}

// The d/H of the first prefix the rule calls settled; -1 when none is.
double first_settled(const std::vector<WallRow>& rows, double window,
                     double tolerance, bool minimum = false) {
  for (std::size_t n = 1; n <= rows.size(); ++n) {
    const std::vector<WallRow> prefix(rows.begin(), rows.begin() + n);
    if (k_settled(prefix, window, tolerance, minimum))
      return prefix.back().d_over_h;
  }
  return -1.0;
}

TEST(WallSettle, ConstantKSettlesThreeWindowsAfterItsPeak) {
  // Every row equals the first, which stays the peak (a later equal row
  // is not larger): three windows of 0.02 after d/H = 0.001.
  const auto rows = rows_of([](double) { return 2.0; }, 0.001, 0.3);
  EXPECT_NEAR(first_settled(rows, 0.02, 0.05), 0.061, 1e-9);
}

TEST(WallSettle, RelaxingPeakSettlesWhereItsWindowsAgree) {
  // Linear rise to a peak of 5 at d/H = 0.1, then K = 2 + 3 exp(-x/l),
  // x = d/H - 0.1, l = 0.02. With windows of w = 0.02 centred at
  // c - 2.5w, c - 1.5w, c - 0.5w (c the last row), the spread of the
  // window means is 3 s e^{-(c - 2.5w - 0.1)/l} (1 - e^{-2w/l}), s =
  // sinh(w/2l)/(w/2l) = 1.0422 (a window's mean of the exponential over
  // its centre value), against 5 % of their mean (~2): settled from
  // c = 0.1 + 2.5w + l ln(3 s (1 - e^{-2}) / (0.05 x 2)) = 0.2160.
  const double l = 0.02;
  const auto k = [l](double d) {
    return d <= 0.1 ? 50.0 * d : 2.0 + 3.0 * std::exp(-(d - 0.1) / l);
  };
  const auto rows = rows_of(k, 0.0005, 0.5);
  const double s = std::sinh(0.5) / 0.5;
  const double expected =
      0.1 + 0.05 + l * std::log(3.0 * s * (1.0 - std::exp(-2.0)) / 0.1);
  EXPECT_NEAR(expected, 0.2160, 5e-4);
  // The windows' mean is a little above 2 there (the tail), hence 2 ms.
  EXPECT_NEAR(first_settled(rows, 0.02, 0.05), expected, 0.002);
}

TEST(WallSettle, SwingingKNeverSettles) {
  // A swing of +-1 around 2 with a period of four windows: consecutive
  // window means differ by ~0.9, far above 5 % of 2.
  const auto k = [](double d) {
    return 2.0 + std::sin(2.0 * std::numbers::pi * d / 0.08);
  };
  EXPECT_LT(first_settled(rows_of(k, 0.001, 1.0), 0.02, 0.05), 0.0);
  // A tolerance wider than the swing accepts it.
  EXPECT_GT(first_settled(rows_of(k, 0.001, 1.0), 0.02, 1.0), 0.0);
}

TEST(WallSettle, ActiveDipSettlesOnlyAfterItsMinimum) {
  // Active: K falls to 0.2 at d/H = 0.004, recovers to 0.3 by 0.006 and
  // stays. The maximum (the d/H = 0 side) is no peak for the rule; the
  // minimum is: not before three windows of 0.001 after it, and at the
  // latest once all three lie on the plateau; in between as soon as the
  // recovery's share of the first window is within 5 %.
  const auto k = [](double d) {
    if (d <= 0.004) return 0.5 - 75.0 * d;
    if (d <= 0.006) return 0.2 + 50.0 * (d - 0.004);
    return 0.3;
  };
  const auto rows = rows_of(k, 0.0001, 0.02);
  const double d = first_settled(rows, 0.001, 0.05, true);
  EXPECT_GE(d, 0.004 + 0.003 - 1e-9);
  EXPECT_LE(d, 0.006 + 0.003 + 1e-9);
  // Read as passive, the falling start is the peak and the dip keeps the
  // windows apart until they have passed it.
  EXPECT_GT(first_settled(rows, 0.001, 0.05, false), 0.006);
}

TEST(WallSettle, WindowsNeedThreeRowsEach) {
  const auto flat = [](double) { return 1.5; };
  // Rows 0.01 apart give windows of 0.02 two rows each: never settled.
  EXPECT_LT(first_settled(rows_of(flat, 0.01, 1.0), 0.02, 0.05), 0.0);
  EXPECT_GT(first_settled(rows_of(flat, 0.005, 1.0), 0.02, 0.05), 0.0);
  EXPECT_FALSE(k_settled({}, 0.02, 0.05));
}

}  // namespace
}  // namespace rampart::dem
