#include "rampart/compare/jobs/voronoi_backfill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rampart/compare/core/output.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/pack_job.hpp"

namespace rampart::compare {

namespace {

double cell_area(const Case& c) {
  const double d = c.get_double("particles.size");
  return std::numbers::pi * d * d / 4.0;
}

bool in_situ(const Case& c) {
  return c.get_string("packing.method") == "in_situ";
}

}  // namespace

bool places_in_situ(const Case& c) {
  return c.get_string("particles.shape") == "voronoi" && in_situ(c);
}

namespace {

// The `pack` case that makes the backfill: the scene's domain (in situ) or
// a strip of its deposit count of cells.
Case backfill_pack_case(const Case& c, const VoronoiSizing& sizing) {
  const double area = cell_area(c);
  packing::Rect domain;
  std::int64_t count = 0;
  if (in_situ(c)) {
    domain = sizing.in_situ_domain;
    count = std::max<std::int64_t>(1, std::llround(domain.area() / area));
  } else {
    count = sizing.deposit_count;
    domain = {0.0, 0.0, sizing.strip_width,
              static_cast<double>(count) * area / sizing.strip_width};
  }
  Case pack = c;
  pack.set("packing.width", domain.width());
  pack.set("packing.height", domain.height());
  pack.set("packing.count", count);
  pack.set("packing.min_edge",
           std::max(c.get_double("packing.min_edge"), kDemMinEdge));
  if (!in_situ(c)) pack.set("packing.skin", 0.0);
  return pack;
}

}  // namespace

double plan_backfill_particles(ScenePlan& plan, const Case& c,
                               const VoronoiSizing& sizing,
                               const std::function<double()>& generated,
                               const std::string& how) {
  if (const std::optional<ScenePlan> v = plan_voronoi_backfill(c, sizing)) {
    plan.append(*v, "backfill.");
    return v->cost_of("cells");
  }
  const double particles = generated();
  plan.add_cost("particles", particles, "particles", how);
  return particles;
}

std::optional<ScenePlan> plan_voronoi_backfill(const Case& c,
                                               const VoronoiSizing& sizing) {
  if (c.get_string("particles.shape") != "voronoi") return std::nullopt;
  ScenePlan plan = plan_pack_job(backfill_pack_case(c, sizing));
  plan.scene = in_situ(c) ? "voronoi in situ" : "voronoi deposited";
  return plan;
}

std::optional<VoronoiBackfill> voronoi_backfill_from_case(
    const Case& c, const VoronoiSizing& sizing) {
  if (c.get_string("particles.shape") != "voronoi") return std::nullopt;
  const Case pack = backfill_pack_case(c, sizing);
  const packing::Rect domain{0.0, 0.0, pack.get_double("packing.width"),
                             pack.get_double("packing.height")};
  PackResult made = make_pack(pack);

  VoronoiBackfill out;
  out.in_situ = in_situ(c);
  out.domain = made.packing.domain;
  out.particles = packing::particles_from_cells(made.packing);
  out.packing = std::move(made.packing);
  out.summary = made.summary;
  out.summary.erase("scene");
  out.summary.erase("rampart_version");
  out.summary["method"] = out.in_situ ? "in_situ" : "deposition";
  out.summary["domain"] = {domain.width(), domain.height()};
  out.summary["min_edge"] = pack.get_double("packing.min_edge");
  return out;
}

VoronoiSizing wall_voronoi_sizing(const Case& c,
                                  const dem::WallSceneOptions& o) {
  const double d = c.get_double("particles.size");
  VoronoiSizing sizing;
  sizing.in_situ_domain = dem::wall_in_situ_domain(o, d);
  sizing.deposit_count = dem::wall_deposit_count(o, d, cell_area(c));
  sizing.strip_width = o.wall.width_ratio * o.wall.height_particles * d;
  return sizing;
}

VoronoiSizing biaxial_voronoi_sizing(const Case& c,
                                     const dem::BiaxialSceneOptions& o) {
  const double d = c.get_double("particles.size");
  VoronoiSizing sizing;
  sizing.in_situ_domain = dem::biaxial_in_situ_domain(o, d);
  sizing.deposit_count = dem::biaxial_deposit_count(o, d, cell_area(c));
  sizing.strip_width = o.biaxial.width_particles * d;
  return sizing;
}

namespace {

void require_in_situ_voronoi(const Case& c) {
  if (c.get_string("particles.shape") != "voronoi")
    throw InputError("particles.shape = \"" + c.get_string("particles.shape") +
                         "\": a block analysis needs \"voronoi\" cells "
                         "placed in situ (or blocks.packing)",
                     "particles.shape");
  if (!in_situ(c))
    throw InputError("packing.method = \"" + c.get_string("packing.method") +
                         "\": a block analysis needs \"in_situ\" (deposited "
                         "particles have no shared edges)",
                     "packing.method");
}

}  // namespace

ScenePlan plan_wall_in_situ_packing(const Case& c) {
  require_in_situ_voronoi(c);
  return *plan_voronoi_backfill(c, wall_voronoi_sizing(c, dem_wall_options(c)));
}

VoronoiBackfill wall_in_situ_packing_from_case(const Case& c) {
  require_in_situ_voronoi(c);
  return *voronoi_backfill_from_case(
      c, wall_voronoi_sizing(c, dem_wall_options(c)));
}

std::optional<dem::WallBackfill> wall_backfill_from_case(
    const Case& c, const dem::WallSceneOptions& o, nlohmann::json* summary) {
  std::optional<VoronoiBackfill> v =
      voronoi_backfill_from_case(c, wall_voronoi_sizing(c, o));
  if (!v) return std::nullopt;
  if (summary) *summary = v->summary;
  if (!v->in_situ) return dem::WallBackfill::deposited(std::move(v->particles));
  dem::WallBackfill b;
  b.particles = std::move(v->particles);
  b.in_situ = true;
  b.domain = v->domain;
  return b;
}

std::optional<dem::BiaxialBackfill> biaxial_backfill_from_case(
    const Case& c, const dem::BiaxialSceneOptions& o, nlohmann::json* summary) {
  std::optional<VoronoiBackfill> v =
      voronoi_backfill_from_case(c, biaxial_voronoi_sizing(c, o));
  if (!v) return std::nullopt;
  if (summary) *summary = v->summary;
  dem::BiaxialBackfill b;
  b.particles = std::move(v->particles);
  b.in_situ = v->in_situ;
  b.domain = v->domain;
  return b;
}

}  // namespace rampart::compare
