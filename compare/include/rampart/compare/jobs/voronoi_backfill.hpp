// Voronoi backfills for the DEM scenes from a case (particles.shape =
// "voronoi"): the tessellation of the `pack` scene (packing.seeds, IMC,
// chamfer, min_edge), sized by the scene so that the cells' mean
// equivalent diameter is particles.size.
//
//   packing.method = "deposition": as many cells as the scene deposits,
//     tessellated in a strip as wide as the scene, no skin shrink (the
//     skin is the Box2D radius around each particle, as for the regular
//     shapes), then dropped like generated shapes.
//   packing.method = "in_situ": the cells fill the scene's domain and are
//     placed where they are, shrunk by packing.skin so neighbours just
//     touch; packing.chamfer > 0 gives the chamfered packing.
//
// packing.width, packing.height and packing.count belong to the `pack`
// scene and are not used here. Tessellation edges shorter than
// kDemMinEdge are collapsed even when packing.min_edge is smaller: Box2D
// welds vertices closer than 2.5 mm.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dem/biaxial_scene.hpp"
#include "rampart/dem/wall_scene.hpp"

namespace rampart::compare {

inline constexpr double kDemMinEdge = 0.003;  // m

struct VoronoiBackfill {
  packing::Packing packing;  // cells and contacts (as shrunk and chamfered)
  packing::ParticleList particles;
  bool in_situ = false;
  packing::Rect domain;    // in situ: the packing's domain
  nlohmann::json summary;  // cells, method, packing description
};

// What a scene needs: the in-situ domain, or the number of cells to
// deposit and the strip width to tessellate them in.
struct VoronoiSizing {
  packing::Rect in_situ_domain;
  int deposit_count = 0;
  double strip_width = 0.0;  // m
};

// The sizing of the wall's and of the biaxial scene's backfill.
VoronoiSizing wall_voronoi_sizing(const Case& c,
                                  const dem::WallSceneOptions& o);
VoronoiSizing biaxial_voronoi_sizing(const Case& c,
                                     const dem::BiaxialSceneOptions& o);

// The checks voronoi_backfill_from_case makes before it tessellates
// (plan_pack_job of the pack case it builds) and the cells it will make;
// nullopt when particles.shape is not "voronoi".
std::optional<ScenePlan> plan_voronoi_backfill(const Case& c,
                                               const VoronoiSizing& sizing);

// The particles a DEM scene's plan counts, added to `plan`: the Voronoi
// cells (that plan appended under "backfill.") when the backfill is
// tessellated, else `generated()` as the cost "particles", `how` its rule.
// `generated` is called only then: it draws the scene's shape sample.
double plan_backfill_particles(ScenePlan& plan, const Case& c,
                               const VoronoiSizing& sizing,
                               const std::function<double()>& generated,
                               const std::string& how);

// The Voronoi backfill of a case, or nullopt when particles.shape is not
// "voronoi"; throws InputError naming the key.
std::optional<VoronoiBackfill> voronoi_backfill_from_case(
    const Case& c, const VoronoiSizing& sizing);

// Whether the case's backfill is placed in situ (particles.shape =
// "voronoi" and packing.method = "in_situ"): no deposition, no trim.
bool places_in_situ(const Case& c);

// The in-situ packing the wall scene of the case places (the very cells
// the DEM wall starts from); throws InputError unless particles.shape =
// "voronoi" and packing.method = "in_situ".
VoronoiBackfill wall_in_situ_packing_from_case(const Case& c);
// Its checks before it tessellates (plan_voronoi_backfill).
ScenePlan plan_wall_in_situ_packing(const Case& c);

// The same sized for the wall and for the biaxial scene.
std::optional<dem::WallBackfill> wall_backfill_from_case(
    const Case& c, const dem::WallSceneOptions& o, nlohmann::json* summary);
std::optional<dem::BiaxialBackfill> biaxial_backfill_from_case(
    const Case& c, const dem::BiaxialSceneOptions& o, nlohmann::json* summary);

}  // namespace rampart::compare
