// Chamfer voids and skin shrink (Li 2020, ch. 4).
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/skin.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart::packing;

namespace {

const Rect kDomain{0, 0, 20, 15};

Packing halton_tessellation(int count) {
  SeedOptions o;
  o.count = count;
  return tessellate(kDomain, make_seeds(kDomain, o));
}

// Distance from point x to segment [a, b].
double point_segment(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(x - a, ab) / dot(ab, ab), 0.0, 1.0);
  return distance(x, a + t * ab);
}

// Gap between two disjoint convex polygons: the closest pair is a vertex
// of one against an edge of the other.
double polygon_gap(const ConvexPolygon& a, const ConvexPolygon& b) {
  double g = INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const ConvexPolygon& p = pass ? b : a;
    const ConvexPolygon& q = pass ? a : b;
    for (const Vec2& v : p.vertices())
      for (std::size_t k = 0; k < q.size(); ++k)
        g = std::min(g, point_segment(v, q[k], q.at_cyclic(k, 1)));
  }
  return g;
}

}  // namespace

TEST(Chamfer, KeepsEveryContactAndShortensItSymmetrically) {
  const Packing base = halton_tessellation(300);
  Packing cut;
  std::string why;
  ASSERT_TRUE(chamfer(base, 0.2, &cut, &why)) << why;
  ASSERT_EQ(cut.contacts.size(), base.contacts.size());
  for (std::size_t i = 0; i < cut.contacts.size(); ++i) {
    const Contact& k = cut.contacts[i];
    EXPECT_NEAR(k.length(), 0.6 * base.contacts[i].length(), 1e-12);
    // The shortened contact is still an edge of both cells, bitwise.
    EXPECT_EQ(cut.cells[k.a][k.edge_a], k.p);
    EXPECT_EQ(cut.cells[k.a].at_cyclic(k.edge_a, 1), k.q);
    EXPECT_EQ(cut.cells[k.b][k.edge_b], k.q);
    EXPECT_EQ(cut.cells[k.b].at_cyclic(k.edge_b, 1), k.p);
  }
  for (const auto& c : cut.cells) EXPECT_TRUE(c.is_convex_ccw(1e-9));
}

TEST(Chamfer, VoidRatioIsPositiveAndGrowsWithTheFraction) {
  const Packing base = halton_tessellation(300);
  EXPECT_NEAR(void_ratio(base), 0.0, 1e-9);
  double last = 0.0;
  for (double f : {0.02, 0.1, 0.2, 0.3, 0.45}) {
    Packing cut;
    std::string why;
    ASSERT_TRUE(chamfer(base, f, &cut, &why));
    const double e = void_ratio(cut);
    EXPECT_GT(e, last) << "fraction " << f;
    last = e;
  }
}

// Unit-square lattice: every corner but the domain's four loses a right
// triangle with legs f, so e = (4n - 4) f^2/2 / (n - (4n - 4) f^2/2).
TEST(Chamfer, LatticeVoidRatioMatchesClosedForm) {
  std::vector<Vec2> s;
  for (int j = 0; j < 15; ++j)
    for (int i = 0; i < 20; ++i) s.push_back({i + 0.5, j + 0.5});
  const Packing base = tessellate(kDomain, s);
  const double f = 0.15, n = 300;
  Packing cut;
  std::string why;
  ASSERT_TRUE(chamfer(base, f, &cut, &why));
  const double removed = (4 * n - 4) * f * f / 2;
  EXPECT_NEAR(void_ratio(cut), removed / (n - removed), 1e-12);
}

TEST(Chamfer, FractionOutOfRangeIsRejected) {
  const Packing base = halton_tessellation(20);
  Packing out;
  std::string why;
  EXPECT_FALSE(chamfer(base, 0.5, &out, &why));
  EXPECT_NE(why.find("chamfer"), std::string::npos);
  EXPECT_FALSE(chamfer(base, -0.1, &out, &why));
}

TEST(Skin, OffsetSquareShrinksBy2t) {
  const ConvexPolygon sq = ConvexPolygon::from_rect({0, 0, 1, 1});
  const ConvexPolygon s = offset_inward(sq, 0.1);
  EXPECT_NEAR(s.area(), 0.64, 1e-15);
  EXPECT_TRUE(offset_inward(sq, 0.5).empty());
}

// Each cell moves inward by t from every shared line, so neighbours end
// exactly 2t apart; across edges that vanished the gap is larger.
TEST(Skin, NeighboursEndExactly2tApart) {
  const Packing base = halton_tessellation(400);
  for (double t : {1e-3, 0.02}) {
    Packing shrunk;
    std::string why;
    ASSERT_TRUE(shrink_by_skin(base, t, &shrunk, &why)) << why;
    int exact = 0;
    for (const Contact& k : shrunk.contacts) {
      const double gap = polygon_gap(shrunk.cells[k.a], shrunk.cells[k.b]);
      EXPECT_GE(gap, 2 * t * (1 - 1e-9));
      if (k.edge_a < 0 || k.edge_b < 0) continue;
      // The two shrunk edges lie on lines exactly 2t apart; where they
      // still face each other (overlap along the line) that is the gap.
      const ConvexPolygon& a = shrunk.cells[k.a];
      const ConvexPolygon& b = shrunk.cells[k.b];
      const Vec2 a0 = a[k.edge_a], a1 = a.at_cyclic(k.edge_a, 1);
      const Vec2 b0 = b[k.edge_b], b1 = b.at_cyclic(k.edge_b, 1);
      const Vec2 u = (1.0 / distance(a0, a1)) * (a1 - a0);
      EXPECT_NEAR(std::abs(cross(u, b0 - a0)), 2 * t, 1e-9 * t + 1e-12);
      EXPECT_NEAR(std::abs(cross(u, b1 - a0)), 2 * t, 1e-9 * t + 1e-12);
      const double overlap = std::min(dot(u, a1 - a0), dot(u, b0 - a0)) -
                             std::max(0.0, dot(u, b1 - a0));
      if (overlap > 0) {
        EXPECT_NEAR(gap, 2 * t, 1e-9 * t + 1e-12)
            << "contact " << k.a << "-" << k.b;
        ++exact;
      }
    }
    EXPECT_GT(exact, static_cast<int>(0.9 * shrunk.contacts.size()));
    for (const auto& c : shrunk.cells) EXPECT_TRUE(c.is_convex_ccw(1e-9));
  }
}

TEST(Skin, ASkinThatWouldCollapseACellIsRejected) {
  const Packing base = halton_tessellation(100);
  double smallest = INFINITY;
  for (const auto& c : base.cells)
    smallest = std::min(smallest, inscribed_radius(c));
  Packing out;
  std::string why;
  EXPECT_TRUE(shrink_by_skin(base, 0.9 * smallest, &out, &why)) << why;
  EXPECT_FALSE(shrink_by_skin(base, 1.01 * smallest, &out, &why));
  EXPECT_NE(why.find("skin"), std::string::npos);
  EXPECT_NE(why.find("collapse cell"), std::string::npos);
}

namespace rampart::packing {
namespace {

TEST(Chamfer, MinEdgeMergesVerticesBox2DWouldWeld) {
  // Uniform seeds give short tessellation edges; with min_edge 3 mm every
  // edge is at least 3 mm, but cutting 10 % off each end of a 3-4 mm edge
  // leaves its cut points 2.4-3.2 mm apart. With min_edge on the chamfer
  // too, no two consecutive vertices are closer than it, cells stay
  // convex, and each surviving contact is still an edge of both cells.
  const Rect domain{0, 0, 40, 20};
  SeedOptions so;
  so.kind = SeedKind::kUniform;
  so.count = 800;
  TessellationOptions to;
  to.min_edge = 0.003;
  const Packing base = tessellate(domain, make_seeds(domain, so), to);
  Packing plain, merged;
  std::string why;
  ASSERT_TRUE(chamfer(base, 0.1, &plain, &why));
  ASSERT_TRUE(chamfer(base, 0.1, &merged, &why, 0.003));
  auto shortest = [](const Packing& p) {
    double m = 1e300;
    for (const ConvexPolygon& c : p.cells)
      for (std::size_t k = 0; k < c.size(); ++k)
        m = std::min(m, distance(c[k], c.at_cyclic(k, 1)));
    return m;
  };
  EXPECT_LT(shortest(plain), 0.003);  // the case being fixed exists
  EXPECT_GE(shortest(merged), 0.003);
  int vanished = 0;
  for (const Contact& k : merged.contacts) {
    if (k.edge_a < 0 || k.edge_b < 0) {
      ++vanished;
      EXPECT_EQ(k.p, k.q);
      continue;
    }
    EXPECT_EQ(merged.cells[k.a][k.edge_a], k.p);
    EXPECT_LT(distance(merged.cells[k.b].at_cyclic(k.edge_b, 1), k.p), 0.0015);
    EXPECT_LT(distance(merged.cells[k.b][k.edge_b], k.q), 0.0015);
  }
  for (const ConvexPolygon& c : merged.cells)
    EXPECT_TRUE(c.is_convex_ccw(1e-9));
  // Merging only trims slivers: the void ratio barely moves.
  EXPECT_NEAR(void_ratio(merged), void_ratio(plain), 1e-4);
  std::printf(
      "[ info ] chamfer min_edge: shortest %.4g -> %.4g m, %d contacts "
      "shrank to a point\n",
      shortest(plain), shortest(merged), vanished);
}

}  // namespace
}  // namespace rampart::packing
