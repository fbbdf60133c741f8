// Every case file shipped in cases/ loads, validates and (for the DEM
// wall) turns into scene options and a backfill the scene accepts, so a
// typo in a shipped case fails here rather than in a user's long run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/voronoi_backfill.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

TEST(ShippedCases, EveryCaseLoadsAndEveryDemCaseBuildsItsScene) {
  int wall_cases = 0, biaxial_cases = 0, block_cases = 0, compare_cases = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(RAMPART_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    Case c;
    ASSERT_NO_THROW(c = load_case_file(entry.path(), {}));
    const std::string& kind = c.get_string("scene.kind");
    if (kind == "wall") {
      ++wall_cases;
      // The documented quick version keeps every wall case small.
      c.set("wall.height_particles", std::int64_t{8});
      c.set("wall.travel_dH", 0.05 * c.get_double("wall.width_ratio"));
      dem::WallSceneOptions o;
      ASSERT_NO_THROW(o = dem_wall_options(c));
      std::optional<dem::WallBackfill> backfill;
      ASSERT_NO_THROW(backfill = wall_backfill_from_case(c, o, nullptr));
      dem::WallScene scene(o, std::move(backfill));
      const dem::RunStatus s = scene.build();
      EXPECT_FALSE(s.failed()) << s.message;
    } else if (kind == "biaxial") {
      ++biaxial_cases;
      c.set("biaxial.width_particles", std::int64_t{10});
      dem::BiaxialSceneOptions o;
      ASSERT_NO_THROW(o = dem_biaxial_options(c));
      std::optional<dem::BiaxialBackfill> backfill;
      ASSERT_NO_THROW(backfill = biaxial_backfill_from_case(c, o, nullptr));
      dem::BiaxialScene scene(o, std::move(backfill));
      const dem::RunStatus s = scene.build();
      EXPECT_FALSE(s.failed()) << s.message;
    } else if (kind == "compare") {
      ++compare_cases;
      // The wall and the biaxial test it implies are valid scenes.
      ASSERT_NO_THROW((void)dem_wall_options(c));
      Case b = c;
      b.set("scene.kind", std::string("biaxial"));
      ASSERT_NO_THROW((void)dem_biaxial_options(b));
    } else if (kind == "dlo-blocks") {
      ++block_cases;
      // The problem is built (packing, interfaces, wall); the small ones
      // are solved by the CLI test.
      VoronoiBackfill b;
      ASSERT_NO_THROW(b = wall_in_situ_packing_from_case(c));
      dlo::BlockWallGeometry g;
      dlo::BlockProblem p;
      Invalid why;
      ASSERT_TRUE(dlo::block_wall_problem(b.packing, block_wall_options(c), &p,
                                          &g, &why))
          << why;
      EXPECT_TRUE(p.validate(&why)) << why;
      EXPECT_GT(g.wall_contacts, 0);
    }
  }
  EXPECT_GE(wall_cases, 12);
  EXPECT_GE(biaxial_cases, 1);
  EXPECT_EQ(block_cases, 6);  // three packings, two sizes
  EXPECT_GE(compare_cases, 17);
}

}  // namespace
}  // namespace rampart::compare
