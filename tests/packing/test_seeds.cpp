// Seed generators: counts, placement, reproducibility (Li 2020, ch. 4).
#include <gtest/gtest.h>

#include "rampart/packing/seeds.hpp"

using namespace rampart::packing;

namespace {
const Rect kDomain{0, 0, 30, 20};
}

TEST(Seeds, RadicalInverseKnownValues) {
  EXPECT_DOUBLE_EQ(radical_inverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(radical_inverse(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(radical_inverse(6, 2), 0.375);        // 110b -> 0.011b
  EXPECT_NEAR(radical_inverse(5, 3), 7.0 / 9.0, 1e-15);  // 12 (base 3) -> 0.21
}

TEST(Seeds, EveryKindStaysInsideAndIsReproducible) {
  for (SeedKind kind : {SeedKind::kUniform, SeedKind::kHalton, SeedKind::kGrid,
                        SeedKind::kRotatedGrid}) {
    SeedOptions o;
    o.kind = kind;
    o.count = 600;
    o.seed = 7;
    const auto a = make_seeds(kDomain, o);
    const auto b = make_seeds(kDomain, o);
    o.seed = 8;
    const auto c = make_seeds(kDomain, o);
    EXPECT_EQ(a, b) << seed_kind_name(kind);
    EXPECT_NE(a, c) << seed_kind_name(kind);
    for (const Vec2& p : a)
      EXPECT_TRUE(kDomain.contains(p)) << seed_kind_name(kind);
    // Uniform and Halton are exact; grids round to a lattice near the count.
    EXPECT_NEAR(static_cast<double>(a.size()), 600.0,
                kind <= SeedKind::kHalton ? 0.0 : 60.0)
        << seed_kind_name(kind);
  }
}

TEST(Seeds, GridPutsOneSeedInEachBlock) {
  SeedOptions o;
  o.kind = SeedKind::kGrid;
  o.count = 6;
  const auto s = make_seeds({0, 0, 3, 2}, o);
  ASSERT_EQ(s.size(), 6u);  // 3 x 2 unit blocks
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      const Vec2 p = s[static_cast<std::size_t>(j * 3 + i)];
      EXPECT_GE(p.x, i);
      EXPECT_LE(p.x, i + 1);
      EXPECT_GE(p.y, j);
      EXPECT_LE(p.y, j + 1);
    }
}

TEST(Seeds, ValidationNamesTheOption) {
  SeedOptions o;
  o.count = 0;
  rampart::Invalid why;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("count"), std::string::npos);
  o.count = 5;
  o.jitter = 1.5;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.message().find("jitter"), std::string::npos);
}
