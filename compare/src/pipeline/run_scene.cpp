#include "rampart/compare/pipeline/run_scene.hpp"

#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/jobs/pack_job.hpp"
#include "rampart/compare/pipeline/compare_job.hpp"

namespace rampart::compare {

void throw_unknown_scene(const std::string& kind) {
  throw InputError(
      "scene.kind = \"" + kind +
          "\": this scene is not available (available: pack, dlo-wall, "
          "dlo-blocks, dlo-footing, wall, biaxial, compare)",
      "scene.kind");
}

nlohmann::json run_scene(const Case& c, const std::filesystem::path& dir) {
  const std::string& kind = c.get_string("scene.kind");
  if (kind == "pack") return run_pack_job(c, dir);
  if (kind == "dlo-wall") return run_dlo_wall_job(c, dir);
  if (kind == "wall") return run_dem_wall_job(c, dir);
  if (kind == "biaxial") return run_dem_biaxial_job(c, dir);
  if (kind == "dlo-blocks") return run_dlo_blocks_job(c, dir);
  if (kind == "dlo-footing") return run_dlo_footing_job(c, dir);
  if (kind == "compare") return run_compare_job(c, dir);
  throw_unknown_scene(kind);
}

void run_study_scene(const Case& c, const std::filesystem::path& dir,
                     const std::filesystem::path& study_out) {
  if (c.get_string("scene.kind") != "compare") {
    (void)run_scene(c, dir);
    return;
  }
  CompareRunOptions o;
  o.jobs = 1;
  o.cache = study_out / "cache";
  (void)run_compare_job(c, dir, o);
}

}  // namespace rampart::compare
