// Inverse Monte-Carlo targeting (Li 2020, ch. 4).
#include <gtest/gtest.h>

#include "dynamic_delaunay.hpp"
#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/imc.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart::packing;

namespace {

const Rect kDomain{0, 0, 20, 20};

std::vector<Vec2> uniform_seeds(int n, std::uint64_t seed) {
  SeedOptions o;
  o.kind = SeedKind::kUniform;
  o.count = n;
  o.seed = seed;
  return make_seeds(kDomain, o);
}

// The documented target (docs/methods/packing.md): 400 uniform seeds in a
// 20 m square, areas normal with mean 1 m2 and SD 0.25 m2 (Poisson cells
// have SD ~0.53), 20 bins.
ImcOptions documented_area_target() {
  ImcOptions o;
  o.descriptor = ImcDescriptor::kArea;
  o.mean = 1.0;
  o.sd = 0.25;
  o.bins = 20;
  o.max_attempts = 20000;
  o.seed = 11;
  return o;
}

std::vector<double> areas(const Packing& p) {
  std::vector<double> a;
  for (const auto& c : p.cells) a.push_back(c.area());
  return a;
}

}  // namespace

// The local cell (domain clipped by neighbour bisectors) that IMC uses
// equals the global tessellation's cell.
TEST(Imc, LocalCellsMatchTheGlobalTessellation) {
  const auto seeds = uniform_seeds(300, 2);
  const Packing p = tessellate(kDomain, seeds);
  DynamicDelaunay dt(seeds);
  std::vector<int> scratch;
  for (int i = 0; i < 300; ++i)
    EXPECT_NEAR(voronoi_cell(dt, i, kDomain, &scratch).area(),
                p.cells[i].area(), 1e-9);
}

TEST(Imc, AreaTargetReducesErrorFivefoldAndIsReproducible) {
  const auto seeds = uniform_seeds(400, 1);
  const ImcOptions o = documented_area_target();
  const ImcResult a = run_imc(kDomain, seeds, o);
  EXPECT_GT(a.accepted, 0);
  EXPECT_LE(a.error_final * 5.0, a.error_initial)
      << "initial " << a.error_initial << " final " << a.error_final;
  // The error IMC tracked is that of the final tessellation.
  const Packing final = tessellate(kDomain, a.seeds);
  EXPECT_NEAR(imc_error(o, areas(final)), a.error_final, 2.0 / 400);
  EXPECT_NEAR(imc_error(o, areas(tessellate(kDomain, seeds))), a.error_initial,
              1e-12);
  // E never rises: moves are accepted only when it drops.
  for (std::size_t k = 1; k < a.steps.size(); ++k)
    EXPECT_LE(a.steps[k].error, a.steps[k - 1].error);
  const ImcResult b = run_imc(kDomain, seeds, o);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_EQ(a.attempts, b.attempts);
}

TEST(Imc, CircularityTargetImproves) {
  const auto seeds = uniform_seeds(400, 4);
  ImcOptions o;
  o.descriptor = ImcDescriptor::kCircularity;
  o.mean = 0.75;
  o.sd = 0.04;
  o.max_attempts = 8000;
  const ImcResult r = run_imc(kDomain, seeds, o);
  EXPECT_LT(r.error_final, 0.5 * r.error_initial);
}

// The default budget (max_attempts = 0) lets the fit run until it stalls:
// on 800 uniform seeds in 40 m x 20 m aimed at areas N(1, 0.15^2) m2 it
// stalls after about 50 trial moves per seed, well inside its cap of 1000,
// and takes eq 4.1's error further down than the former fixed 20 000
// moves did (measured through rampart run: 7.0x against 3.7x).
TEST(Imc, TheDefaultBudgetRunsUntilTheFitStalls) {
  const Rect domain{0, 0, 40, 20};
  SeedOptions so;
  so.kind = SeedKind::kUniform;
  so.count = 800;
  so.seed = 1;
  const std::vector<Vec2> seeds = make_seeds(domain, so);
  ImcOptions o;
  o.descriptor = ImcDescriptor::kArea;
  o.mean = 1.0;
  o.sd = 0.15;
  ASSERT_EQ(o.max_attempts, 0);
  EXPECT_EQ(imc_attempt_cap(o, 800), 800 * kImcAttemptsPerSeed);
  const ImcResult open = run_imc(domain, seeds, o);
  o.max_attempts = 20000;
  const ImcResult capped = run_imc(domain, seeds, o);
  EXPECT_EQ(open.stop_reason, "stalled");
  EXPECT_LT(open.attempts, 800 * kImcAttemptsPerSeed);
  EXPECT_EQ(capped.stop_reason, "max_attempts");
  EXPECT_GT(open.attempts, capped.attempts);
  EXPECT_LT(open.error_final, 0.75 * capped.error_final);
  EXPECT_GT(open.error_initial / open.error_final, 5.0);
}

TEST(Imc, TargetBinsSumToOneAndMeanMustFitTheTiling) {
  ImcOptions o = documented_area_target();
  double s = 0;
  for (double h : imc_target(o)) s += h;
  EXPECT_NEAR(s, 1.0, 1e-15);
  rampart::Invalid why;
  EXPECT_TRUE(o.validate(kDomain, 400, &why)) << why;
  o.mean = 2.0;
  EXPECT_FALSE(o.validate(kDomain, 400, &why));
  EXPECT_NE(why.message().find("mean"), std::string::npos);
}
