#include "rampart/compare/wall_backfill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rampart/compare/pack_job.hpp"

namespace rampart::compare {

WallBackfillResult wall_backfill_from_case(const Case& c,
                                           const dem::WallSceneOptions& o) {
  WallBackfillResult out;
  if (c.get_string("particles.shape") != "voronoi") return out;

  const double d = c.get_double("particles.size");
  const double cell_area = std::numbers::pi * d * d / 4.0;
  const bool in_situ = c.get_string("packing.method") == "in_situ";
  packing::Rect domain;
  std::int64_t count = 0;
  if (in_situ) {
    domain = dem::wall_in_situ_domain(o, d);
    count = std::max<std::int64_t>(1, std::llround(domain.area() / cell_area));
  } else {
    count = dem::wall_deposit_count(o, d, cell_area);
    const double width = o.wall.width_ratio * o.wall.height_particles * d;
    domain = {0.0, 0.0, width, static_cast<double>(count) * cell_area / width};
  }

  Case pack = c;
  pack.set("packing.width", domain.width());
  pack.set("packing.height", domain.height());
  pack.set("packing.count", count);
  pack.set("packing.min_edge",
           std::max(c.get_double("packing.min_edge"), kDemMinEdge));
  if (!in_situ) pack.set("packing.skin", 0.0);
  PackResult made = make_pack(pack);

  out.backfill = in_situ ? dem::WallBackfill::placed(made.packing)
                         : dem::WallBackfill::deposited(
                               packing::particles_from_cells(made.packing));
  out.summary = made.summary;
  out.summary.erase("scene");
  out.summary.erase("rampart_version");
  out.summary["method"] = in_situ ? "in_situ" : "deposition";
  out.summary["domain"] = {domain.width(), domain.height()};
  out.summary["min_edge"] = pack.get_double("packing.min_edge");
  return out;
}

}  // namespace rampart::compare
