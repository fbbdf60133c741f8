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
