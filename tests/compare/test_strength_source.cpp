// The biaxial strength source of a wall case: one content hash per
// distinct backfill, and a cached run reused instead of repeated.
#include <gtest/gtest.h>

#include <filesystem>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/jobs/strength_source.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

Case quick_wall() {
  Case c;
  c.set("scene.kind", std::string("wall"));
  c.set("particles.shape", std::string("disc"));
  c.set("particles.size_max", 1.2);
  c.set("biaxial.width_particles", std::int64_t{6});
  c.set("biaxial.axial_strain_limit", 0.005);
  return c;
}

TEST(StrengthSource, HashFollowsTheParticlesNotTheWall) {
  const Case a = quick_wall();
  Case b = a;
  b.set("wall.friction", 0.3);
  b.set("dlo.nodes", std::int64_t{500});
  EXPECT_EQ(biaxial_content_hash(a), biaxial_content_hash(b));
  Case c = a;
  c.set("particles.shape", std::string("hexagon"));
  EXPECT_NE(biaxial_content_hash(a), biaxial_content_hash(c));
  Case d = a;
  d.set("scene.seed", std::int64_t{2});
  EXPECT_NE(biaxial_content_hash(a), biaxial_content_hash(d));
  EXPECT_EQ(biaxial_content_hash(a).size(), 16u);
  EXPECT_EQ(biaxial_case_for(a).get_string("scene.kind"), "biaxial");
}

TEST(StrengthSource, SecondRequestReusesTheFinishedRun) {
  const fs::path cache = fs::temp_directory_path() / "rampart_strength_cache";
  fs::remove_all(cache);
  const Case a = quick_wall();
  bool reused = true;
  const nlohmann::json first = cached_biaxial_summary(a, cache, &reused);
  EXPECT_FALSE(reused);
  ASSERT_TRUE(first.contains("phi_peak_deg"));
  Case b = a;
  b.set("wall.friction", 0.3);  // another wall, the same backfill
  const nlohmann::json second = cached_biaxial_summary(b, cache, &reused);
  EXPECT_TRUE(reused);
  EXPECT_EQ(first["state_hash"], second["state_hash"]);
  int folders = 0;
  for (const auto& e : fs::directory_iterator(cache))
    folders += e.is_directory();
  EXPECT_EQ(folders, 1);
}

}  // namespace
}  // namespace rampart::compare
