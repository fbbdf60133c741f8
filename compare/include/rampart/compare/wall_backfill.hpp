// Voronoi backfills for the DEM wall from a case (particles.shape =
// "voronoi"): the tessellation of the `pack` scene (packing.seeds, IMC,
// chamfer, min_edge), sized by the wall so that the cells' mean
// equivalent diameter is particles.size.
//
//   packing.method = "deposition": as many cells as the scene deposits
//     (wall_deposit_count), tessellated in a W-wide strip, no skin shrink
//     (the skin is the Box2D radius around each particle, as for the
//     regular shapes), then dropped like generated shapes.
//   packing.method = "in_situ": the cells fill the wall's domain
//     (wall_in_situ_domain) and are placed where they are, shrunk by
//     packing.skin so neighbours just touch; packing.chamfer > 0 gives the
//     chamfered packing.
//
// packing.width, packing.height and packing.count belong to the `pack`
// scene and are not used here. Tessellation edges shorter than
// kDemMinEdge are collapsed even when packing.min_edge is smaller: Box2D
// welds vertices closer than 2.5 mm.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "rampart/compare/case_file.hpp"
#include "rampart/dem/wall_scene.hpp"

namespace rampart::compare {

inline constexpr double kDemMinEdge = 0.003;  // m

struct WallBackfillResult {
  std::optional<dem::WallBackfill> backfill;  // empty: generated shapes
  nlohmann::json summary;  // cells, method, packing description; or null
};

// The backfill a case asks for; throws InputError naming the key.
WallBackfillResult wall_backfill_from_case(const Case& c,
                                           const dem::WallSceneOptions& o);

}  // namespace rampart::compare
