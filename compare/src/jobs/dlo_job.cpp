#include "rampart/compare/jobs/dlo_job.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "jobs/case_keys.hpp"
#include "jobs/mechanism_vtk.hpp"
#include "rampart/base/angles.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/dlo/mechanism.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::compare {
namespace {

// The case keys that feed dlo::WallOptions (and the Problem built from it)
// and dlo::DloOptions, by the modules' field names.
constexpr CaseKey kWallKeys[] = {
    {"phi", "dlo.phi"},
    {"delta", "dlo.delta"},
    {"height", "dlo.height"},
    {"width", "dlo.width"},
    {"raise", "dlo.raise"},
    {"gamma", "dlo.gamma"},
    {"cohesion", "dlo.cohesion"},
    {"base_phi", "dlo.base_phi"},
    {"surcharge", "dlo.surcharge"},
    {"condition", "wall.condition"},
    // The lattice a slender domain would need (dlo::make_node_layout).
    {"nodes", "dlo.nodes"},
};
// dlo::FootingOptions: its soil and its size.
constexpr CaseKey kFootingKeys[] = {
    {"phi", "footing.phi"},     {"cohesion", "footing.cohesion"},
    {"gamma", "footing.gamma"}, {"breadth", "footing.breadth"},
    {"depth", "footing.depth"}, {"extent", "footing.extent"},
    {"nodes", "dlo.nodes"},
};
constexpr CaseKey kSolverKeys[] = {
    {"nodes", "dlo.nodes"},
    {"solver", "dlo.solver"},
    {"tolerance", "dlo.tolerance"},
    {"time_limit", "dlo.time_limit"},
};

// The solve's result, with the settings it ran with (dlo.solver,
// dlo.adaptive) and the version.
nlohmann::json solve_summary(const dlo::DloResult& r,
                             const dlo::DloOptions& o) {
  nlohmann::json s = r;
  // A solve that returns converged (an adaptive run out of rounds fails,
  // exit 3): no warning of its own.
  s["warnings"] = nlohmann::json::array();
  s["solver"] = o.solver;
  s["adaptive"] = o.adaptive;
  s["rampart_version"] = kVersion;
  return s;
}

// A refused call is the input's fault (options, problem: exit 2 under the
// case key) or the assembly's (an invalid LP model: exit 1), never a solve
// that failed; only a solved model that is not optimal is exit 3.
dlo::DloResult solve_or_throw(const dlo::Problem& p, const dlo::DloOptions& o,
                              std::span<const CaseKey> problem_keys) {
  dlo::DloResult r = dlo::solve_dlo(p, o);
  switch (r.call) {
    case dlo::LpCall::kSolved:
      break;
    case dlo::LpCall::kInvalidOptions:
      throw_refused(r.invalid, kSolverKeys, "DLO options: ");
    case dlo::LpCall::kInvalidProblem:
      throw_refused(r.invalid, problem_keys, "DLO problem: ");
    case dlo::LpCall::kInvalidModel:
      throw Error(ExitCode::kFailure,
                  "internal error: the DLO assembled an LP its solver "
                  "refused: " +
                      r.message);
  }
  if (r.termination != dlo::LpTermination::kOptimal) {
    const std::string why = std::string("DLO ") +
                            dlo::termination_name(r.termination) + ": " +
                            r.message;
    throw SolveError(why);
  }
  return r;
}

// What solve_dlo checks before it assembles anything, the options (given
// checked) and the node lattice of the problem (its vertices must be
// lattice points), and the size of what it then builds.
void plan_solve(const dlo::Problem& p, const dlo::DloOptions& o,
                std::span<const CaseKey> problem_keys, ScenePlan* plan) {
  dlo::NodeLayout layout;
  Invalid why;
  if (!dlo::make_node_layout(p, o.nodes, &layout, &why, o.spacing, o.grading))
    throw_refused(why, problem_keys, "DLO problem: ");
  plan->check("DLO: solver options, the node lattice of the problem");
  const double n = static_cast<double>(layout.position.size());
  plan->add_cost("nodes", n, "nodes",
                 "the lattice built for dlo.nodes (its vertices on lattice "
                 "points)");
  plan->add_cost("node_pairs", n * (n - 1) / 2, "pairs",
                 "every pair is visited once per adaptive round; the "
                 "potential discontinuities are those whose lattice offsets "
                 "have gcd 1, about 6/pi^2 of them");
  plan->add_cost("memory_min", n * n, "bytes",
                 "the n x n table of which node pairs are in the LP, one "
                 "byte each; the LP comes on top (the full LP, dlo.adaptive "
                 "= false, holds every potential discontinuity)");
}

void write_outputs(const dlo::Problem& p, const dlo::DloResult& r,
                   nlohmann::json* summary, const std::filesystem::path& dir,
                   const Case& resolved) {
  require_finite_summary(*summary);
  write_resolved_case(dir, resolved);
  write_json_atomic(dir / "mechanism.json", dlo::mechanism_json(p, r));
  write_file_atomic(dir / "mechanism.svg", dlo::mechanism_svg(p, r));
  if (resolved.get_selection("output.vtk").any())
    (*summary)["vtk"] = write_dlo_vtk(dir, p, r);
  write_json_atomic(dir / "summary.json", with_units(*summary, case_path_unit));
}

}  // namespace

dlo::WallOptions dlo_wall_options(const Case& c) {
  dlo::WallOptions w;
  const double size = c.get_double("particles.size");
  w.height =
      c.get_double("dlo.height") > 0
          ? c.get_double("dlo.height")
          : static_cast<double>(c.get_int("wall.height_particles")) * size;
  w.width = c.get_double("dlo.width") > 0
                ? c.get_double("dlo.width")
                : c.get_double("wall.width_ratio") * w.height;
  if (c.get_double("dlo.width") <= 0 &&
      c.get_string("dlo.width_from") == "mechanism") {
    // As far as Coulomb's critical plane through the toe reaches, plus
    // the margin: his planar wedge reaches further than the curved
    // mechanisms of a rough wall, so a domain this wide holds them.
    const bool passive = c.get_string("wall.mode") != "active";
    const double t = rad(theory::coulomb_critical_plane_deg(
        c.get_double("dlo.phi"), c.get_double("dlo.delta"), passive));
    w.width =
        std::max(0.5, (1.0 + c.get_double("dlo.width_margin")) / std::tan(t)) *
        w.height;
  }
  w.condition = c.get_string("wall.condition")[0];
  w.raise =
      c.get_double("dlo.raise") > 0 ? c.get_double("dlo.raise") : 5.0 * size;
  w.mode = c.get_string("wall.mode") == "active" ? dlo::WallMode::kActive
                                                 : dlo::WallMode::kPassive;
  w.soil.friction_deg = c.get_double("dlo.phi");
  w.soil.cohesion = c.get_double("dlo.cohesion");
  w.soil.unit_weight = c.get_double("dlo.gamma");
  w.wall_friction_deg = c.get_double("dlo.delta");
  w.base_friction_deg = c.get_double("dlo.base_phi");
  w.surcharge = c.get_double("dlo.surcharge");
  Invalid why;
  if (!w.validate(&why)) throw_refused(why, kWallKeys);
  return w;
}

Case dlo_wall_case_for(const Case& c, double phi_deg, double delta_deg) {
  Case d = c;
  d.set("scene.kind", std::string("dlo-wall"));
  d.set("dlo.phi", phi_deg);
  d.set("dlo.delta", std::min(delta_deg, phi_deg));
  d.set("dlo.base_phi", deg(std::atan(c.get_double("particles.friction"))));
  d.validate();
  return d;
}

dlo::DloOptions dlo_solver_options(const Case& c) {
  dlo::DloOptions o;
  o.nodes = int_field(c, "dlo.nodes");
  o.solver = c.get_string("dlo.solver");
  o.adaptive = c.get_bool("dlo.adaptive");
  o.time_limit = c.get_double("dlo.time_limit");
  o.tolerance = c.get_double("dlo.tolerance");
  Invalid why;
  if (!o.validate(&why)) throw_refused(why, kSolverKeys);
  return o;
}

double earth_pressure_coefficient(const dlo::WallOptions& w,
                                  double wall_force) {
  return 2.0 * wall_force / (w.soil.unit_weight * w.height * w.height);
}

ScenePlan plan_dlo_wall_job(const Case& c) {
  const dlo::WallOptions w = dlo_wall_options(c);
  const dlo::DloOptions o = dlo_solver_options(c);
  ScenePlan plan;
  plan.scene = "dlo-wall";
  plan.check("DLO wall: geometry, soil and wall options");
  plan_solve(dlo::wall_problem(w), o, kWallKeys, &plan);
  return plan;
}

nlohmann::json run_dlo_wall_job(const Case& c,
                                const std::filesystem::path& dir) {
  (void)plan_dlo_wall_job(c);  // every check before the LP is built
  const dlo::WallOptions w = dlo_wall_options(c);
  const dlo::DloOptions o = dlo_solver_options(c);
  // Before computing: the folder's earlier results stop counting now.
  prepare_output_dir(dir);
  const dlo::Problem p = dlo::wall_problem(w);
  const dlo::DloResult r = solve_or_throw(p, o, kWallKeys);
  // The block moves along +x (passive) or -x (active); the force on the
  // wall from the soil is what holds it, so active flips the sign.
  const double wall_force =
      w.mode == dlo::WallMode::kPassive ? r.block_force : -r.block_force;
  nlohmann::json s = solve_summary(r, o);
  s["scene"] = "dlo-wall";
  s["mode"] = w.mode == dlo::WallMode::kPassive ? "passive" : "active";
  s["condition"] = std::string(1, w.condition);
  s["phi"] = w.soil.friction_deg;
  s["delta"] = w.wall_friction_deg;
  s["height"] = w.height;
  s["width"] = w.width;
  s["gamma"] = w.soil.unit_weight;
  s["lambda"] = wall_force;
  s["K"] = earth_pressure_coefficient(w, wall_force);
  write_outputs(p, r, &s, dir, c);
  return s;
}

dlo::FootingOptions dlo_footing_options(const Case& c) {
  dlo::FootingOptions f;
  f.breadth = c.get_double("footing.breadth");
  f.depth = c.get_double("footing.depth");
  f.extent = c.get_double("footing.extent");
  f.soil.cohesion = c.get_double("footing.cohesion");
  f.soil.friction_deg = c.get_double("footing.phi");
  f.soil.unit_weight = c.get_double("footing.gamma");
  f.rough = c.get_bool("footing.rough");
  return f;
}

ScenePlan plan_dlo_footing_job(const Case& c) {
  const dlo::FootingOptions f = dlo_footing_options(c);
  const dlo::DloOptions o = dlo_solver_options(c);
  Invalid why;
  if (!f.validate(&why)) throw_refused(why, kFootingKeys);
  ScenePlan plan;
  plan.scene = "dlo-footing";
  plan.check("DLO footing: size and soil options");
  plan_solve(dlo::footing_problem(f), o, kFootingKeys, &plan);
  return plan;
}

nlohmann::json run_dlo_footing_job(const Case& c,
                                   const std::filesystem::path& dir) {
  (void)plan_dlo_footing_job(c);  // every check before the LP is built
  const dlo::FootingOptions f = dlo_footing_options(c);
  const dlo::DloOptions o = dlo_solver_options(c);
  Invalid why;
  if (!f.validate(&why)) throw_refused(why, kFootingKeys);
  // Before computing: the folder's earlier results stop counting now.
  prepare_output_dir(dir);
  const dlo::Problem p = dlo::footing_problem(f);
  const dlo::DloResult r = solve_or_throw(p, o, kFootingKeys);
  nlohmann::json s = solve_summary(r, o);
  s["scene"] = "dlo-footing";
  // The model is the half footing: the full collapse load is twice its force.
  const double load = 2.0 * r.block_force;
  s["lambda"] = load;
  s["breadth"] = f.breadth;
  s["cohesion"] = f.soil.cohesion;
  s["phi"] = f.soil.friction_deg;
  if (f.soil.cohesion > 0) s["Nc"] = load / (f.soil.cohesion * f.breadth);
  write_outputs(p, r, &s, dir, c);
  return s;
}

}  // namespace rampart::compare
