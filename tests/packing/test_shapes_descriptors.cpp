// Particle shapes and descriptors (Li 2020, chs 4-5), against
// exact values.
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/shapes.hpp"

using namespace rampart::packing;

// Golden table: regular n-gons have circularity cos(pi/n),
// min Feret = 2 * apothem for even n and apothem + circumradius for odd n.
TEST(Descriptors, RegularPolygonCircularityIsCosPiOverN) {
  for (int n = 3; n <= 24; ++n) {
    const ParticleShape s = regular_polygon_shape(n, 2.0);
    EXPECT_NEAR(circularity(s), std::cos(M_PI / n), 1e-12) << n;
    const double apothem = std::cos(M_PI / n);
    EXPECT_NEAR(min_feret(s), n % 2 ? apothem + 1.0 : 2.0 * apothem, 1e-12)
        << n;
  }
}

TEST(Descriptors, SquareAndRectangle) {
  const ConvexPolygon sq = ConvexPolygon::from_rect({0, 0, 2.5, 2.5});
  EXPECT_NEAR(min_feret(sq), 2.5, 1e-15);
  EXPECT_NEAR(max_feret(sq), 2.5 * std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(aspect_ratio(sq), 1.0, 1e-15);
  const ConvexPolygon rect = ConvexPolygon::from_rect({0, 0, 3, 1});
  EXPECT_NEAR(min_feret(rect), 1.0, 1e-15);
  EXPECT_NEAR(aspect_ratio(rect), 3.0, 1e-15);
  EXPECT_NEAR(circularity(rect), 0.5 / std::hypot(1.5, 0.5), 1e-12);
}

// 3-4-5 right triangle: inradius (a + b - c)/2 = 1, circumradius c/2 = 2.5.
TEST(Descriptors, RightTriangleCircles) {
  const ConvexPolygon t({{0, 0}, {4, 0}, {0, 3}});
  const Circle in = largest_inscribed_circle(t);
  EXPECT_NEAR(in.radius, 1.0, 1e-12);
  EXPECT_NEAR(in.centre.x, 1.0, 1e-12);
  EXPECT_NEAR(in.centre.y, 1.0, 1e-12);
  EXPECT_NEAR(smallest_enclosing_circle(t).radius, 2.5, 1e-12);
  // Obtuse triangle: the enclosing circle is the longest side's.
  EXPECT_NEAR(
      smallest_enclosing_circle(ConvexPolygon({{0, 0}, {10, 0}, {5, 1}}))
          .radius,
      5.0, 1e-12);
}

TEST(Descriptors, DiscDescriptors) {
  const ParticleShape d = disc_shape(0.8);
  EXPECT_DOUBLE_EQ(circularity(d), 1.0);
  EXPECT_DOUBLE_EQ(min_feret(d), 0.8);
  EXPECT_NEAR(d.area(), M_PI * 0.16, 1e-15);
}

// Hand-computed: sizes 1..10, linear interpolation at p (n - 1):
// D10 = 1.9, D30 = 3.7, D60 = 6.4, U = 6.4/1.9, Z = 3.7^2/(6.4 * 1.9).
TEST(Descriptors, GradingMatchesHandComputedExample) {
  const Grading g = grading(std::vector<double>{7, 3, 10, 1, 5, 9, 2, 8, 4, 6});
  EXPECT_NEAR(g.d10, 1.9, 1e-12);
  EXPECT_NEAR(g.d30, 3.7, 1e-12);
  EXPECT_NEAR(g.d60, 6.4, 1e-12);
  EXPECT_NEAR(g.uniformity, 6.4 / 1.9, 1e-12);
  EXPECT_NEAR(g.curvature, 3.7 * 3.7 / (6.4 * 1.9), 1e-12);
}

// Discs of diameter 1 on a unit square lattice: e = (1 - pi/4) / (pi/4)
// in any whole number of lattice cells.
TEST(Descriptors, VoidRatioOfDiscLattice) {
  ParticleList discs;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      Particle p;
      p.id = j * 6 + i;
      p.shape = disc_shape(1.0);
      p.position = {i + 0.5, j + 0.5};
      discs.push_back(p);
    }
  EXPECT_NEAR(void_ratio_in(discs, {1, 1, 4, 5}), (1 - M_PI / 4) / (M_PI / 4),
              1e-12);
  // A region cut through disc centres sees the same ratio by symmetry.
  EXPECT_NEAR(void_ratio_in(discs, {0.5, 0.5, 5.5, 3.5}),
              (1 - M_PI / 4) / (M_PI / 4), 1e-12);
}

TEST(Shapes, RandomDodecagonsAreValidAndReproducible) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const ParticleShape s = random_polygon_shape(12, 1.0, 1.0, seed);
    ASSERT_EQ(s.polygon.size(), 12u);
    EXPECT_TRUE(s.polygon.is_convex_ccw());
    EXPECT_NEAR(s.polygon.centroid().x, 0.0, 1e-12);
    EXPECT_NEAR(s.polygon.centroid().y, 0.0, 1e-12);
    // Vertices on the circle of diameter 1 about the original centre.
    EXPECT_LE(smallest_enclosing_circle(s.polygon).radius, 0.5 + 1e-12);
    EXPECT_GT(circularity(s.polygon), std::cos(M_PI / 3));
  }
  EXPECT_EQ(random_polygon_shape(12, 1.0, 1.0, 5).polygon.vertices(),
            random_polygon_shape(12, 1.0, 1.0, 5).polygon.vertices());
}

// Stretching compresses y by exactly 1/aspect_ratio and leaves x alone
// (same seed, same angles), and the mean length/width of the stretched
// shapes is near the stretch (irregular angles add some elongation).
TEST(Shapes, ElongatedDodecagonsFollowTheAspectRatio) {
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const ConvexPolygon round =
        random_polygon_shape(12, 1.0, 1.0, seed).polygon;
    const ConvexPolygon flat =
        random_polygon_shape(12, 1.0, 1.875, seed).polygon;
    EXPECT_NEAR(flat.bounding_box().width(), round.bounding_box().width(),
                1e-12);
    EXPECT_NEAR(flat.bounding_box().height(),
                round.bounding_box().height() / 1.875, 1e-12);
    sum += aspect_ratio(flat);
  }
  EXPECT_NEAR(sum / 200, 1.875, 0.15 * 1.875);
}

TEST(Shapes, HexagonsDiscsAndSizeRanges) {
  ShapeOptions o;
  o.family = ShapeFamily::kDisc;
  o.size = 0.4;
  o.size_max = 1.6;
  const ParticleList discs = make_particles(500, o);
  double lo = 1e9, hi = 0;
  for (const auto& p : discs) {
    lo = std::min(lo, 2 * p.shape.radius);
    hi = std::max(hi, 2 * p.shape.radius);
  }
  EXPECT_GE(lo, 0.4);
  EXPECT_LE(hi, 1.6);
  EXPECT_LT(lo, 0.45);
  EXPECT_GT(hi, 1.55);
  const ParticleShape h = hexagon_shape(1.0);
  EXPECT_NEAR(h.area(), 3 * std::sqrt(3.0) / 2 * 0.25, 1e-14);
  rampart::Invalid why;
  o.size_max = 0.3;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("size_max"), std::string::npos);
}
