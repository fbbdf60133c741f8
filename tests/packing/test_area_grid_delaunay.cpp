// Solid-area grids (local void ratios) and the Delaunay triangulation of a
// point set, against exact values.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rampart/packing/delaunay.hpp"
#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/shapes.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart::packing;

// A void-free tessellation fills every cell: e = 0 in each (the cells'
// clipped areas sum to the cell area up to rounding, 1e-9 relative), and
// the grid's solid sums to the domain's area. The last column and row are
// cut at the domain edge.
TEST(AreaGrid, VoidFreeTessellationHasZeroVoidRatioInEveryCell) {
  const Rect domain{0, 0, 10.3, 6.1};
  SeedOptions so;
  so.count = 300;
  const Packing p = tessellate(domain, make_seeds(domain, so));
  ASSERT_FALSE(p.cells.empty());
  const AreaGrid g = solid_area_grid(particles_from_cells(p), domain, 2.0);
  EXPECT_EQ(g.nx, 6);
  EXPECT_EQ(g.ny, 4);
  EXPECT_NEAR(g.cell_rect(5, 3).x1, 10.3, 1e-15);
  EXPECT_NEAR(g.cell_rect(5, 3).y1, 6.1, 1e-15);
  double sum = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      EXPECT_NEAR(g.void_ratio(i, j), 0.0, 1e-9) << i << "," << j;
      sum += g.solid[static_cast<std::size_t>(j) * g.nx + i];
    }
  EXPECT_NEAR(sum / domain.area(), 1.0, 1e-12);
}

// Unit discs on a unit lattice: every whole lattice cell has e = (1 -
// pi/4) / (pi/4); a disc straddling four grid cells splits its area
// among them exactly.
TEST(AreaGrid, DiscLatticeAndStraddlingDisc) {
  ParticleList discs;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      Particle q;
      q.id = j * 4 + i;
      q.shape = disc_shape(1.0);
      q.position = {i + 0.5, j + 0.5};
      discs.push_back(q);
    }
  const AreaGrid g = solid_area_grid(discs, {0, 0, 4, 4}, 1.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(g.void_ratio(i, j), (1 - M_PI / 4) / (M_PI / 4), 1e-12);

  Particle one;
  one.shape = disc_shape(1.0);
  one.position = {1.0, 1.0};  // on the corner of four cells
  const AreaGrid s = solid_area_grid({one}, {0, 0, 2, 2}, 1.0);
  for (double a : s.solid) EXPECT_NEAR(a, M_PI / 16, 1e-12);
  EXPECT_TRUE(
      std::isinf(solid_area_grid({one}, {5, 5, 6, 6}, 1.0).void_ratio(0, 0)));
}

// n points, h of them on the hull, in general position: 2n - h - 2
// triangles (Euler), all counter-clockwise, covering the hull's area.
TEST(Delaunay, TriangleCountOrientationAndArea) {
  const Rect domain{0, 0, 7, 5};
  SeedOptions so;
  so.count = 200;
  so.kind = SeedKind::kUniform;
  std::vector<Vec2> pts = make_seeds(domain, so);
  // Hull: the four corners added (every other point is strictly inside).
  for (Vec2 c : {Vec2{0, 0}, Vec2{7, 0}, Vec2{7, 5}, Vec2{0, 5}})
    pts.push_back(c);
  const auto tris = delaunay_triangles(pts);
  EXPECT_EQ(tris.size(), 2 * pts.size() - 4 - 2);
  double area = 0;
  for (const auto& t : tris) {
    const Vec2 a = pts[t[0]], b = pts[t[1]], c = pts[t[2]];
    const double twice = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(twice, 0.0);
    area += 0.5 * twice;
  }
  EXPECT_NEAR(area, domain.area(), 1e-9);
}

TEST(Delaunay, DegenerateInputs) {
  EXPECT_TRUE(delaunay_triangles({}).empty());
  EXPECT_TRUE(delaunay_triangles({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(delaunay_triangles({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).empty());
  // A duplicate takes no part: one triangle, three distinct indices.
  const auto t = delaunay_triangles({{0, 0}, {1, 0}, {0, 1}, {1, 0}});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(std::set<int>(t[0].begin(), t[0].end()).size(), 3u);
}
