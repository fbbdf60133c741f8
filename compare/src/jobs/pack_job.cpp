#include "rampart/compare/jobs/pack_job.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "jobs/case_keys.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/imc.hpp"
#include "rampart/packing/packing_io.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/skin.hpp"
#include "rampart/packing/voronoi.hpp"

namespace rampart::compare {

namespace pk = rampart::packing;

namespace {

// The case keys that feed pk::SeedOptions and pk::ImcOptions.
constexpr CaseKey kSeedKeys[] = {
    {"count", "packing.count"},
    {"jitter", "packing.jitter"},
    {"angle", "packing.angle"},
};
constexpr CaseKey kImcKeys[] = {
    {"mean", "packing.imc.mean"},
    {"sd", "packing.imc.sd"},
    {"bins", "packing.imc.bins"},
    {"max_attempts", "packing.imc.max_attempts"},
    {"tries_per_seed", "packing.imc.tries_per_seed"},
    {"tolerance", "packing.imc.tolerance"},
};

}  // namespace

pk::SeedOptions pack_seed_options(const Case& c) {
  pk::SeedOptions o;
  if (!pk::parse_seed_kind(c.get_string("packing.seeds"), &o.kind))
    throw InputError("packing.seeds: unknown seed kind", "packing.seeds");
  o.count = int_field(c, "packing.count");
  o.seed = static_cast<std::uint64_t>(c.get_int("scene.seed"));
  o.angle_deg = c.get_double("packing.angle");
  o.jitter = c.get_double("packing.jitter");
  Invalid why;
  if (!o.validate(&why)) throw_refused(why, kSeedKeys);
  return o;
}

pk::ImcOptions pack_imc_options(const Case& c) {
  pk::ImcOptions o;
  o.descriptor = c.get_string("packing.imc.target") == "area"
                     ? pk::ImcDescriptor::kArea
                     : pk::ImcDescriptor::kCircularity;
  o.mean = c.get_double("packing.imc.mean");
  o.sd = c.get_double("packing.imc.sd");
  o.bins = int_field(c, "packing.imc.bins");
  o.max_attempts = int_field(c, "packing.imc.max_attempts");
  o.tries_per_seed = int_field(c, "packing.imc.tries_per_seed");
  o.tolerance = c.get_double("packing.imc.tolerance");
  // A stream of its own, so the seeds and the moves never share draws.
  o.seed = static_cast<std::uint64_t>(c.get_int("scene.seed")) * 2 + 1;
  return o;
}

void check_imc_options(const pk::ImcOptions& o, const pk::Rect& domain,
                       int seeds) {
  Invalid why;
  if (!o.validate(domain, seeds, &why)) throw_refused(why, kImcKeys);
}

namespace {

std::string imc_series(const pk::ImcResult& r) {
  CsvWriter csv(csv_header({"iteration", "attempts", "accepted", "error"}));
  csv.add_row({0, 0, 0, r.error_initial});
  for (const pk::ImcStep& s : r.steps)
    csv.add_row(
        {double(s.iteration), double(s.attempts), double(s.accepted), s.error});
  return csv.str();
}

}  // namespace

namespace {

// The seeds of a case, once every check that needs no tessellation has
// passed: the seed options, a seed inside the domain, the IMC options
// against the seeds.
struct CheckedSeeds {
  pk::Rect domain;
  pk::SeedOptions options;
  std::vector<pk::Vec2> seeds;
  std::optional<pk::ImcOptions> imc;
};

CheckedSeeds checked_seeds(const Case& c) {
  CheckedSeeds s;
  s.domain = {0.0, 0.0, c.get_double("packing.width"),
              c.get_double("packing.height")};
  s.options = pack_seed_options(c);
  s.seeds = pk::make_seeds(s.domain, s.options);
  if (s.seeds.empty())
    throw InputError("packing.count = " + std::to_string(s.options.count) +
                         ": the rotated grid left no seed inside the domain",
                     "packing.count");
  if (c.get_string("packing.imc.target") != "none") {
    s.imc = pack_imc_options(c);
    check_imc_options(*s.imc, s.domain, static_cast<int>(s.seeds.size()));
  }
  return s;
}

}  // namespace

ScenePlan plan_pack_job(const Case& c) {
  const CheckedSeeds s = checked_seeds(c);
  ScenePlan plan;
  plan.scene = "pack";
  plan.check("packing: seed options, a seed inside the domain" +
             std::string(s.imc ? ", IMC options" : ""));
  plan.add_cost("cells", static_cast<double>(s.seeds.size()), "cells",
                "one per seed of the rotated grid inside the domain");
  if (s.imc)
    plan.add_cost(
        "imc.max_attempts",
        packing::imc_attempt_cap(*s.imc, static_cast<int>(s.seeds.size())),
        "trial moves",
        "packing.imc.max_attempts (0: until the fit stalls, at "
        "most 1000 per seed), each a local re-tessellation");
  return plan;
}

PackResult make_pack(const Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckedSeeds checked = checked_seeds(c);
  const pk::Rect domain = checked.domain;
  const pk::SeedOptions& so = checked.options;
  std::vector<pk::Vec2> seeds = std::move(checked.seeds);

  PackResult out;
  nlohmann::json imc_summary;
  if (checked.imc) {
    const pk::ImcResult r = pk::run_imc(domain, seeds, *checked.imc);
    seeds = r.seeds;
    imc_summary = r;
    imc_summary["target"] = c.get_string("packing.imc.target");
    out.imc_csv = imc_series(r);
  }

  pk::TessellationOptions tessellation;
  tessellation.min_edge = c.get_double("packing.min_edge");
  pk::TessellationReport report;
  pk::Packing p = pk::tessellate(domain, seeds, tessellation, &report);
  if (!report.ok) {
    if (report.option == "min_edge")
      throw InputError("packing." + report.error, "packing.min_edge");
    throw SolveError("tessellation failed: " + report.error);
  }
  std::string why;
  pk::Packing cut;
  if (!pk::chamfer(p, c.get_double("packing.chamfer"), &cut, &why,
                   tessellation.min_edge))
    throw InputError("packing." + why, "packing.chamfer");
  if (!pk::shrink_by_skin(cut, c.get_double("packing.skin"), &out.packing, &why,
                          tessellation.min_edge))
    throw InputError("packing." + why, "packing.skin");

  // The packing's statistics and what became of the seeds, and what the
  // case layer knows of the run.
  nlohmann::json s = pk::packing_statistics(out.packing);
  s["warnings"] = nlohmann::json::array();
  s["scene"] = "pack";
  s["rampart_version"] = kVersion;
  s["seeds"] = report;
  s["seeds"]["kind"] = c.get_string("packing.seeds");
  s["seeds"]["seed"] = c.get_int("scene.seed");
  s["seeds"]["requested"] = so.count;
  s["chamfer"] = out.packing.chamfer;
  s["skin"] = out.packing.skin;
  if (!imc_summary.is_null()) s["imc"] = imc_summary;
  s["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  require_finite_summary(s);
  out.summary = std::move(s);
  return out;
}

nlohmann::json run_pack_job(const Case& c, const std::filesystem::path& dir) {
  // Before computing: the folder's earlier results stop counting now.
  prepare_output_dir(dir);
  PackResult r = make_pack(c);
  write_resolved_case(dir, c);
  write_json_atomic(dir / "packing.json", pk::packing_to_json(r.packing));
  write_file_atomic(dir / "packing.svg", pk::packing_svg(r.packing));
  if (!r.imc_csv.empty()) write_file_atomic(dir / "imc.csv", r.imc_csv);
  // The summary goes last: its presence marks a complete run.
  write_json_atomic(dir / "summary.json",
                    with_units(r.summary, case_path_unit));
  return r.summary;
}

}  // namespace rampart::compare
