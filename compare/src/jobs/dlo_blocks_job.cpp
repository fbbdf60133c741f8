#include "rampart/compare/jobs/dlo_blocks_job.hpp"

#include <fstream>
#include <string>

#include "jobs/case_keys.hpp"
#include "jobs/mechanism_vtk.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/compare/jobs/voronoi_backfill.hpp"
#include "rampart/dlo/block_mechanism.hpp"
#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/packing_io.hpp"

namespace rampart::compare {
namespace {

// Standard gravity: K does not depend on it, the forces in the outputs do.
constexpr double kGravity = 9.81;  // m/s2

packing::Packing read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("blocks.packing = \"" + path + "\": cannot be read",
                     "blocks.packing");
  try {
    packing::Packing p = packing::packing_from_json(nlohmann::json::parse(in));
    if (p.cells.empty())
      throw InputError("blocks.packing = \"" + path +
                           "\": holds no cells (a particle list has no "
                           "shared edges; give a tessellation)",
                       "blocks.packing");
    return p;
  } catch (const packing::PackingFormatError& e) {
    throw InputError(e.why(), "blocks.packing",
                     "blocks.packing = \"" + path + "\": ");
  } catch (const nlohmann::json::exception& e) {
    throw InputError("blocks.packing = \"" + path + "\": " + e.what(),
                     "blocks.packing");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError("blocks.packing = \"" + path + "\": " + e.what(),
                     "blocks.packing");
  }
}

// The case keys that feed dlo::BlockWallOptions, by its field names.
constexpr CaseKey kBlockKeys[] = {
    {"condition", "wall.condition"},
    {"friction", "particles.friction"},
    {"cohesion", "blocks.cohesion"},
    {"wall_friction", "wall.friction"},
    {"base_friction", "blocks.base_friction"},
    {"unit_weight", "particles.density"},
    {"raise", "dlo.raise"},
    {"surcharge", "blocks.surcharge"},
};

constexpr CaseKey kSolverKey[] = {{"solver", "dlo.solver"}};

// What the blocks of a packing break is the packing's fault: the file
// blocks.packing names, or, when it names none, the case's own in-situ
// packing (built from the packing and particles keys), as the key says.
[[noreturn]] void throw_packing_refused(const Invalid& why,
                                        const std::string& path) {
  throw InputError(
      why, "blocks.packing",
      path.empty() ? "block wall: " : "blocks.packing = \"" + path + "\": ");
}

}  // namespace

dlo::BlockWallOptions block_wall_options(const Case& c) {
  dlo::BlockWallOptions o;
  o.condition = c.get_string("wall.condition")[0];
  o.mode = c.get_string("wall.mode") == "active" ? dlo::WallMode::kActive
                                                 : dlo::WallMode::kPassive;
  o.friction = c.get_double("particles.friction");
  o.cohesion = c.get_double("blocks.cohesion");
  o.wall_friction = c.get_double("wall.friction");
  o.base_friction = c.get_double("blocks.base_friction");
  o.unit_weight = c.get_double("particles.density") * kGravity;
  const double raise = c.get_double("dlo.raise");
  o.raise = raise > 0 ? raise : -1.0;
  o.surcharge = c.get_double("blocks.surcharge");
  Invalid why;
  if (!o.validate(&why)) throw_refused(why, kBlockKeys);
  return o;
}

namespace {

// The packing, the options and the problem of a run, every check made.
struct BlocksInput {
  std::string path;  // blocks.packing; empty: the case's own packing
  packing::Packing pk;
  nlohmann::json source;
  dlo::BlockWallOptions o;
  dlo::BlockWallGeometry g;
  dlo::BlockProblem problem;
};

BlocksInput blocks_input(const Case& c) {
  BlocksInput in;
  in.path = c.get_string("blocks.packing");
  if (in.path.empty()) {
    VoronoiBackfill b = wall_in_situ_packing_from_case(c);
    in.pk = std::move(b.packing);
    in.source = b.summary;
    in.source["from"] = "case";
  } else {
    in.pk = read_packing(in.path);
    in.source = {{"from", in.path}};
  }
  in.o = block_wall_options(c);
  Invalid why;
  if (!dlo::block_wall_problem(in.pk, in.o, &in.problem, &in.g, &why)) {
    if (why.field == "packing") throw_packing_refused(why, in.path);
    throw_refused(why, kBlockKeys, "block wall: ");
  }
  return in;
}

}  // namespace

ScenePlan plan_dlo_blocks_job(const Case& c) {
  ScenePlan plan;
  plan.scene = "dlo-blocks";
  const std::string path = c.get_string("blocks.packing");
  if (path.empty()) {
    // The case's own packing is made by tessellating: its checks before.
    plan.append(plan_wall_in_situ_packing(c), "packing.");
    (void)block_wall_options(c);
    plan.check("block wall options");
    plan.add_cost("blocks", plan.cost_of("packing.cells"), "blocks",
                  "one per cell of the in-situ packing");
    return plan;
  }
  const BlocksInput in = blocks_input(c);
  plan.inputs.push_back(path);
  plan.check("blocks.packing: read and checked, every cell and contact");
  plan.check("block wall options, the wall problem of the packing");
  plan.add_cost("blocks", static_cast<double>(in.problem.blocks.size()),
                "blocks", "the cells of blocks.packing");
  plan.add_cost("interfaces", static_cast<double>(in.problem.interfaces.size()),
                "interfaces",
                "the contacts and the edges on the wall, the base and the "
                "right wall, each an interface of the LP");
  return plan;
}

nlohmann::json run_dlo_blocks_job(const Case& c,
                                  const std::filesystem::path& dir) {
  // Every check before anything is computed: the case's own packing's
  // before it is tessellated, a packing file's as it is read.
  if (c.get_string("blocks.packing").empty()) (void)plan_dlo_blocks_job(c);
  // Before computing: the folder's earlier results stop counting now.
  prepare_output_dir(dir);
  BlocksInput in = blocks_input(c);
  const std::string& path = in.path;
  const packing::Packing& pk = in.pk;
  const nlohmann::json& source = in.source;
  const dlo::BlockWallOptions& o = in.o;
  const dlo::BlockWallGeometry& g = in.g;
  const dlo::BlockProblem& problem = in.problem;
  dlo::BlockSolveOptions so;
  so.solver = c.get_string("dlo.solver");
  const dlo::BlockResult r = dlo::solve_blocks(problem, so);
  // A refused call is never a failed solve (exit 3): see dlo_job.cpp.
  switch (r.call) {
    case dlo::LpCall::kSolved:
      break;
    case dlo::LpCall::kInvalidProblem:
      throw_packing_refused(r.invalid, path);
    case dlo::LpCall::kInvalidOptions:
      throw_refused(r.invalid, kSolverKey);
    case dlo::LpCall::kInvalidModel:
      throw Error(ExitCode::kFailure,
                  "internal error: the block analysis built an LP its solver "
                  "refused: " +
                      r.message);
  }
  if (!r.ok())
    throw SolveError(std::string("block analysis ") +
                     dlo::termination_name(r.termination) + ": " + r.message);
  const bool passive = o.mode == dlo::WallMode::kPassive;
  // The solve's result, the problem's size and the wall's geometry, and
  // what the case layer knows of the run.
  nlohmann::json summary = r;
  summary["warnings"] = nlohmann::json::array();
  summary.update(nlohmann::json(problem));
  summary.update(nlohmann::json(g));
  summary["scene"] = "dlo-blocks";
  summary["K"] = dlo::block_wall_K(r.lambda, g);
  summary["wall_force"] = r.lambda;
  summary["mode"] = passive ? "passive" : "active";
  summary["condition"] = std::string(1, o.condition);
  summary["void_ratio"] = packing::void_ratio(pk);
  summary["chamfer"] = pk.chamfer;
  summary["skin"] = pk.skin;
  summary["solver"] = so.solver;
  summary["packing"] = source;
  summary["rampart_version"] = kVersion;
  summary["case"] = c.to_json();
  require_finite_summary(summary);
  write_resolved_case(dir, c);
  write_json_atomic(dir / "packing.json", packing::packing_to_json(pk));
  write_json_atomic(dir / "mechanism.json",
                    dlo::block_mechanism_json(problem, r));
  write_file_atomic(dir / "mechanism.svg",
                    dlo::block_mechanism_svg(problem, r));
  if (c.get_selection("output.vtk").any())
    summary["vtk"] = write_blocks_vtk(dir, problem, r);
  write_json_atomic(dir / "summary.json", with_units(summary, case_path_unit));
  return summary;
}

}  // namespace rampart::compare
