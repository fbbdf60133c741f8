// Confined Voronoi tessellation (Li 2020, ch. 4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "rampart/packing/seeds.hpp"
#include "rampart/packing/voronoi.hpp"
#include "random.hpp"
#include "tessellation_checks.hpp"

using namespace rampart::packing;
using rampart::packing::testing::expect_valid_tiling;

namespace {

const Rect kDomain{-3, 1, 27, 21};  // 30 x 20, off the origin on purpose

Packing tessellate_ok(const std::vector<Vec2>& seeds, const Rect& d = kDomain,
                      TessellationReport* out = nullptr) {
  TessellationReport r;
  Packing p = tessellate(d, seeds, {}, &r);
  EXPECT_TRUE(r.ok) << r.error;
  if (out) *out = r;
  return p;
}

double coefficient_of_variation(const Packing& p) {
  double mean = 0, m2 = 0;
  for (const auto& c : p.cells) mean += c.area();
  mean /= p.cells.size();
  for (const auto& c : p.cells) m2 += (c.area() - mean) * (c.area() - mean);
  return std::sqrt(m2 / p.cells.size()) / mean;
}

// Brute force: the cell containing a point belongs to the nearest seed.
void expect_voronoi_property(const Packing& p, int samples) {
  Random rng(99);
  for (int s = 0; s < samples; ++s) {
    const Vec2 x{rng.uniform(p.domain.x0, p.domain.x1),
                 rng.uniform(p.domain.y0, p.domain.y1)};
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < p.seeds.size(); ++i)
      if (distance(x, p.seeds[i]) < distance(x, p.seeds[nearest])) nearest = i;
    const ConvexPolygon& c = p.cells[nearest];
    bool inside = true;
    for (std::size_t k = 0; k < c.size(); ++k)
      if (cross(c.at_cyclic(k, 1) - c[k], x - c[k]) < -1e-9) inside = false;
    EXPECT_TRUE(inside) << "sample " << s << " not in its nearest seed's cell";
  }
}

}  // namespace

TEST(Voronoi, EverySeedKindTilesTheDomain) {
  for (SeedKind kind : {SeedKind::kUniform, SeedKind::kHalton, SeedKind::kGrid,
                        SeedKind::kRotatedGrid}) {
    SeedOptions o;
    o.kind = kind;
    o.count = 2000;
    o.seed = 3;
    const auto seeds = make_seeds(kDomain, o);
    const Packing p = tessellate_ok(seeds);
    ASSERT_EQ(p.cells.size(), seeds.size());
    expect_valid_tiling(p, seed_kind_name(kind));
    expect_voronoi_property(p, 300);
  }
}

TEST(Voronoi, AdjacencyIsSymmetricAndMatchesSharedEdges) {
  SeedOptions o;
  o.kind = SeedKind::kUniform;
  o.count = 500;
  const Packing p = tessellate_ok(make_seeds(kDomain, o));
  const auto n = p.neighbour_lists();
  for (std::size_t i = 0; i < n.size(); ++i)
    for (int j : n[i]) {
      const auto& back = n[static_cast<std::size_t>(j)];
      EXPECT_NE(std::find(back.begin(), back.end(), static_cast<int>(i)),
                back.end());
    }
  // Euler: every interior edge is one contact, so the contacts plus the
  // boundary edges account for every cell edge exactly once per side.
  std::size_t edges = 0;
  for (const auto& c : p.cells) edges += c.size();
  std::size_t boundary = 0;
  for (const auto& c : p.cells)
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2 a = c[k], b = c.at_cyclic(k, 1);
      if ((a.x == b.x && (a.x == kDomain.x0 || a.x == kDomain.x1)) ||
          (a.y == b.y && (a.y == kDomain.y0 || a.y == kDomain.y1)))
        ++boundary;
    }
  EXPECT_EQ(edges, 2 * p.contacts.size() + boundary);
}

// Low-discrepancy and stratified seeds give more even cells than
// independent uniform seeds (Li 2020, ch. 4).
TEST(Voronoi, HaltonAndGridAreNarrowerThanUniform) {
  SeedOptions o;
  o.count = 3000;
  o.seed = 5;
  o.kind = SeedKind::kUniform;
  const double cv_uniform =
      coefficient_of_variation(tessellate_ok(make_seeds(kDomain, o)));
  o.kind = SeedKind::kHalton;
  const double cv_halton =
      coefficient_of_variation(tessellate_ok(make_seeds(kDomain, o)));
  o.kind = SeedKind::kGrid;
  const double cv_grid =
      coefficient_of_variation(tessellate_ok(make_seeds(kDomain, o)));
  // Poisson-Voronoi cells have CV ~ 0.53 (Okabe et al., Spatial
  // Tessellations, 2000, table 5.5.1); the others must be clearly lower.
  EXPECT_NEAR(cv_uniform, 0.53, 0.05);
  EXPECT_LT(cv_halton, 0.8 * cv_uniform);
  EXPECT_LT(cv_grid, 0.8 * cv_uniform);
}

// Rotated grid at 60 deg: contact directions cluster near the rotated
// axes (60 and 150 deg, i.e. 60 and -30 mod 180).
TEST(Voronoi, RotatedGridAlignsContactsWithTheRotatedAxes) {
  SeedOptions o;
  o.kind = SeedKind::kRotatedGrid;
  o.count = 1500;
  o.angle_deg = 60.0;
  o.jitter = 0.3;
  const Packing p = tessellate_ok(make_seeds(kDomain, o));
  double aligned = 0, total = 0;
  for (const Contact& c : p.contacts) {
    double a = std::atan2(c.q.y - c.p.y, c.q.x - c.p.x) * 180.0 / M_PI;
    a = std::fmod(a + 360.0, 90.0);  // both axes fold to 60 mod 90 = 60
    const double off = std::min(std::abs(a - 60.0), 90.0 - std::abs(a - 60.0));
    total += c.length();
    if (off < 15.0) aligned += c.length();
  }
  EXPECT_GT(aligned / total, 0.75);
}

TEST(Voronoi, SingleSeedIsTheWholeDomain) {
  const Packing p = tessellate_ok({{0, 5}});
  ASSERT_EQ(p.cells.size(), 1u);
  EXPECT_EQ(p.cells[0].size(), 4u);
  EXPECT_NEAR(p.cells[0].area(), kDomain.area(), 1e-9);
  EXPECT_TRUE(p.contacts.empty());
}

TEST(Voronoi, CoincidentSeedsMerge) {
  std::vector<Vec2> s = {{1, 5}, {10, 10}, {1, 5}, {20, 15}, {10, 10 + 1e-13}};
  TessellationReport r;
  const Packing p = tessellate_ok(s, kDomain, &r);
  EXPECT_EQ(r.merged_seeds, 2);
  EXPECT_EQ(p.cells.size(), 3u);
  expect_valid_tiling(p, "coincident");
}

TEST(Voronoi, SeedsOnTheBoundaryAndCornersAreMovedInside) {
  std::vector<Vec2> s = {{-3, 1}, {27, 21}, {-3, 10}, {10, 1},
                         {27, 5}, {12, 21}, {10, 10}};
  TessellationReport r;
  const Packing p = tessellate_ok(s, kDomain, &r);
  EXPECT_EQ(r.moved_seeds, 6);
  ASSERT_EQ(p.cells.size(), 7u);
  expect_valid_tiling(p, "boundary seeds");
}

TEST(Voronoi, SeedOutsideTheDomainIsRejected) {
  TessellationReport r;
  const Packing p = tessellate(kDomain, {{0, 5}, {40, 5}}, {}, &r);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("seed 1"), std::string::npos);
  EXPECT_TRUE(p.cells.empty());
}

TEST(Voronoi, CollinearSeedsGiveStrips) {
  std::vector<Vec2> s;
  for (int i = 0; i < 10; ++i) s.push_back({-3 + 1.5 + 3 * i, 11});
  const Packing p = tessellate_ok(s);
  expect_valid_tiling(p, "collinear horizontal");
  for (const auto& c : p.cells) EXPECT_NEAR(c.area(), 3 * 20, 1e-9);
  std::vector<Vec2> diag;
  for (int i = 0; i < 12; ++i) diag.push_back({-2 + 2.2 * i, 2 + 1.5 * i});
  expect_valid_tiling(tessellate_ok(diag), "collinear diagonal");
}

// A square lattice puts four co-circular seeds round every Voronoi
// vertex: the zero-length edges must merge, leaving unit squares with
// four vertices and edge contacts only.
TEST(Voronoi, LatticeSeedsGiveExactSquares) {
  std::vector<Vec2> s;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 30; ++i) s.push_back({-3 + 0.5 + i, 1 + 0.5 + j});
  const Packing p = tessellate_ok(s);
  expect_valid_tiling(p, "lattice");
  for (const auto& c : p.cells) {
    EXPECT_EQ(c.size(), 4u);
    EXPECT_NEAR(c.area(), 1.0, 1e-12);
  }
  EXPECT_EQ(p.contacts.size(), static_cast<std::size_t>(29 * 20 + 30 * 19));
}

// An unjittered lattice at 45 deg is co-circular everywhere and cut by
// the edges at arbitrary points; a millimetre domain tests the relative
// tolerances.
TEST(Voronoi, GridWithoutJitterAndTinyDomainStillTile) {
  SeedOptions o;
  o.kind = SeedKind::kRotatedGrid;
  o.jitter = 0.0;
  o.angle_deg = 45.0;
  o.count = 800;
  expect_valid_tiling(tessellate_ok(make_seeds(kDomain, o)), "rotated lattice");
  const Rect tiny{0, 0, 1e-3, 2e-3};
  o.kind = SeedKind::kUniform;
  o.count = 300;
  expect_valid_tiling(tessellate_ok(make_seeds(tiny, o), tiny),
                      "millimetre domain");
}

// Box2D welds polygon vertices closer than 0.0025 m; a minimum edge of
// 0.003 m must leave no edge shorter than that, keep the tiling exact and
// keep every cell convex (a Halton packing of 1600 cells has 42 shorter
// edges without it).
TEST(Voronoi, MinimumEdgeLengthCollapsesShortEdges) {
  const Rect d{0, 0, 40, 40};
  SeedOptions o;
  o.count = 1600;
  TessellationOptions t;
  t.min_edge = 0.003;
  TessellationReport r;
  const Packing p = tessellate(d, make_seeds(d, o), t, &r);
  ASSERT_TRUE(r.ok) << r.error;
  expect_valid_tiling(p, "min_edge");
  for (const auto& c : p.cells)
    for (std::size_t k = 0; k < c.size(); ++k)
      EXPECT_GE(distance(c[k], c.at_cyclic(k, 1)), 0.0025);
}
