#include "rampart/compare/jobs/dem_wall_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "jobs/case_keys.hpp"
#include "jobs/dem_vtk.hpp"
#include "jobs/scene_groups.hpp"
#include "rampart/base/angles.hpp"
#include "rampart/base/version.hpp"
#include "rampart/compare/case/case_schema.hpp"
#include "rampart/compare/case/inertial_rates.hpp"
#include "rampart/compare/core/csv.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/compare/core/run_time_model.hpp"
#include "rampart/compare/core/units.hpp"
#include "rampart/compare/core/warnings.hpp"
#include "rampart/compare/jobs/voronoi_backfill.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::compare {
namespace {

// series.csv columns, in WallRow's order.
const std::vector<std::string> kSeriesColumns = {"step",
                                                 "time",
                                                 "d",
                                                 "d_over_H",
                                                 "P",
                                                 "T",
                                                 "tan_delta",
                                                 "H",
                                                 "e",
                                                 "K",
                                                 "global_height",
                                                 "global_e",
                                                 "heave",
                                                 "coordination",
                                                 "kinetic_energy",
                                                 "inertial_number",
                                                 "wall_contacts",
                                                 "P_mean",
                                                 "T_mean",
                                                 "K_mean"};

std::vector<double> series_row(const dem::WallRow& r) {
  return {static_cast<double>(r.step),
          r.time,
          r.d,
          r.d_over_h,
          r.P,
          r.T,
          r.tan_delta,
          r.H,
          r.e,
          r.K,
          r.global_height,
          r.global_e,
          r.heave,
          r.coordination,
          r.kinetic_energy,
          r.inertial_number,
          static_cast<double>(r.wall_contacts),
          r.P_mean,
          r.T_mean,
          r.K_mean};
}

}  // namespace

double wall_width_ratio(const Case& c) {
  if (c.get_string("wall.width_from") == "ratio")
    return c.get_double("wall.width_ratio");
  // The critical Coulomb plane from the toe for the expected phi and the
  // most friction a wall contact can carry (Box2D mixes sqrt(mu_w mu)),
  // capped at phi; its reach H cot(t), plus the margin.
  const double phi = c.get_double("wall.mechanism_phi");
  const double contact = std::sqrt(c.get_double("wall.friction") *
                                   c.get_double("particles.friction"));
  const double delta = std::min(phi, deg(std::atan(contact)));
  const bool passive = c.get_string("wall.mode") == "passive";
  const double t = rad(theory::coulomb_critical_plane_deg(phi, delta, passive));
  return 1.0 / std::tan(t) +
         c.get_double("wall.width_margin") /
             static_cast<double>(c.get_int("wall.height_particles"));
}

dem::WallSceneOptions dem_wall_options(const Case& c) {
  dem::WallSceneOptions o;
  o.seed = static_cast<std::uint64_t>(c.get_int("scene.seed"));
  if (!dem::parse_wall_mode(c.get_string("wall.mode"), &o.wall.mode) ||
      !dem::parse_wall_condition(c.get_string("wall.condition"),
                                 &o.wall.condition))
    throw InputError("wall.mode / wall.condition: unknown value", "wall.mode");
  o.wall.height_particles =
      static_cast<double>(c.get_int("wall.height_particles"));
  o.wall.width_ratio = wall_width_ratio(c);
  o.wall.friction = c.get_double("wall.friction");
  o.wall.velocity = c.get_double("wall.velocity");
  o.wall.inertial_number = c.get_double("wall.inertial_number");
  o.wall.travel_dH = c.get_double("wall.travel_dH");
  o.stop.when_settled = c.get_string("wall.stop") == "settled";
  o.stop.window = c.get_double("wall.settle_window");
  o.stop.tolerance = c.get_double("wall.settle_tolerance");
  // Voronoi cells come from wall_backfill_from_case, not from the scene.
  read_scene_groups(c, &o.particles, &o.packing, &o.dem);
  o.output.interval = c.get_double("output.interval");
  o.output.snapshots = c.get_doubles("output.snapshots");
  o.output.void_ratio_cell = c.get_double("output.void_ratio_cell");
  Invalid why;
  if (!o.validate(&why)) {
    // The width of a mechanism-sized backfill is derived: blame the choice
    // that derived it, quoting the derived value.
    if (why.field == "wall.width_ratio" &&
        c.get_string("wall.width_from") == "mechanism")
      throw InputError(why, "wall.width_from",
                       "wall.width_from = \"mechanism\": the Coulomb "
                       "wedge's reach gives ");
    // The scene names its fields by their case keys ("wall.friction").
    throw_refused(why, {});
  }
  return o;
}

namespace {

// The run-time model's stages of a wall run (core/run_time_model.hpp).
RunTimeEstimate wall_run_time(const Case& c, const dem::WallSceneOptions& o,
                              double particles, double motion_steps) {
  const std::string shape = c.get_string("particles.shape");
  const bool in_situ = places_in_situ(c);
  const double d = nominal_particle_size(c);
  const double W = o.wall.width_ratio * o.wall.height_particles * d;
  const dem::Stepping setup = o.dem.setup_stepping();
  RunTimeEstimate e;
  if (!in_situ)
    e.stages.push_back({"deposit",
                        deposition_steps(particles, d, W, o.dem.gravity,
                                         setup.dt, o.dem.deposition_rest),
                        particles,
                        us_per_particle_step(shape, true, particles)});
  const double settled = us_per_particle_step(shape, false, particles);
  e.stages.push_back({"ramp",
                      static_cast<double>(o.ramp.changes) *
                          static_cast<double>(o.ramp.steps_between),
                      particles, settled});
  e.stages.push_back({"motion", motion_steps, particles, settled});
  return e;
}

}  // namespace

ScenePlan plan_dem_wall_job(const Case& c) {
  const dem::WallSceneOptions o = dem_wall_options(c);
  ScenePlan plan;
  plan.scene = "wall";
  plan.check(
      "wall scene options: every bound, the motion within limits.max_steps");
  const double particles = plan_backfill_particles(
      plan, c, wall_voronoi_sizing(c, o),
      [&] { return dem::wall_generated_particles(o); },
      "deposited before the trim: the fill (retained height, "
      "wall base in B, 1.5 d) over W at solid fraction 0.8, +5 %");
  const double steps = std::ceil(dem::wall_travel_steps(o));
  plan.add_cost("motion_steps", steps, "steps",
                "wall.travel_dH x H0 / (wall.velocity x dem.dt), H0 about "
                "(wall.height_particles + 1.25) x particles.size (the fill "
                "measured as the wall starts); fewer with wall.stop = "
                "\"settled\"");
  plan.add_cost("particle_steps", particles * steps, "particle steps",
                "particles x motion_steps, what the motion's time scales "
                "with");
  plan.add_cost("deposition_steps_max",
                static_cast<double>(o.dem.deposition_max_steps), "steps",
                "the settling cap, dem.deposition_max_steps (none in situ)");
  plan.add_cost("snapshots", static_cast<double>(o.output.snapshots.size()),
                "copies of the assembly", "output.snapshots");
  if (c.get_selection("output.vtk").any())
    plan.add_cost("vtk_frames",
                  static_cast<double>(vtk_frame_targets(c).size()), "frames",
                  "output.vtk: at most this many, three .vtp files each in "
                  "vtk/ (a value the run does not reach writes none)");
  const RunTimeEstimate t = wall_run_time(c, o, particles, steps);
  plan.add_cost("predicted_seconds", t.seconds(), "s",
                t.text() +
                    " by the run-time model of docs/benchmarks.md (this "
                    "machine's costs per particle-step)");
  return plan;
}

nlohmann::json run_dem_wall_job(const Case& c,
                                const std::filesystem::path& dir) {
  const ScenePlan plan = plan_dem_wall_job(c);  // every check first
  const dem::WallSceneOptions o = dem_wall_options(c);
  // Before computing: the folder's earlier results stop counting now.
  prepare_output_dir(dir);
  nlohmann::json backfill_summary;
  dem::WallScene scene(o, wall_backfill_from_case(c, o, &backfill_summary));
  print_loading_rate(c, "wall");
  const std::string label = run_label(c, "wall");
  print_predicted_time(plan, label);
  ProgressLine progress(label);
  scene.set_progress([&progress](const dem::WallRow& row, double f) {
    if (row.step == 0) progress.start();
    char detail[64];
    std::snprintf(detail, sizeof detail, "d/H %.4f  K %.3f", row.d_over_h,
                  row.K_mean);
    progress(f, row.step, detail);
  });
  // ParaView files as the frames arrive: none is kept in memory.
  const bool vtk = c.get_selection("output.vtk").any();
  DemVtkSeries vtk_series(dir, "wall", "d_over_H");
  if (vtk)
    scene.set_frames(vtk_frame_targets(c),
                     [&](const dem::AssemblyFrame& f) { vtk_series.write(f); });
  const dem::WallResult r = scene.run();
  if (r.status.kind == dem::Termination::kInvalidInput)
    throw InputError(r.status.message);
  if (r.status.failed())
    throw SolveError(std::string("DEM wall ") +
                     dem::termination_name(r.status.kind) + ": " +
                     r.status.message);

  CsvWriter series(csv_header(kSeriesColumns));
  for (const dem::WallRow& row : r.rows) series.add_row(series_row(row));
  // The scene's result, and what the case layer knows of the run.
  nlohmann::json summary = r;
  summary["scene"] = "wall";
  summary["loading_rate"] = loading_rate_json(c, "wall", r.summary.wall_speed);
  summary["mode"] = dem::wall_mode_name(o.wall.mode);
  summary["condition"] = dem::wall_condition_name(o.wall.condition);
  summary["width_ratio"] = o.wall.width_ratio;
  summary["stop"] = dem::stop_json(o.stop, r.summary);
  summary["backfill"] = backfill_summary;
  summary["rampart_version"] = kVersion;
  summary["case"] = c.to_json();
  if (vtk) summary["vtk"] = vtk_series.summary();
  add_dem_wall_warnings(summary);
  // K at d/H = 0.5 % exists only if the wall got there; any other
  // non-finite number is a failed run.
  set_result(summary, "K_at_0.5pct", r.summary.K_at_half_percent,
             !(r.summary.d_over_h_final >= 0.005),
             "the wall stopped at d/H = " +
                 format_number(r.summary.d_over_h_final) + ", before 0.5 %");
  require_finite_summary(summary);
  write_resolved_case(dir, c);
  series.write(dir / "series.csv");
  if (vtk) vtk_series.finish();
  write_json_atomic(dir / "snapshots.json",
                    dem::wall_snapshots_json(r.snapshots));
  write_json_atomic(dir / "summary.json", with_units(summary, case_path_unit));
  return summary;
}

}  // namespace rampart::compare
