#include "jobs/dem_vtk.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

constexpr const char* kKinds[] = {"particles", "contacts", "boundaries"};

// The frame's clock as field data of each file: the measure (and, under
// VTK's own name TimeValue, the same number, so a file opened alone sits
// at its d/H on ParaView's time axis), the target, the time and the step.
void add_clock(const dem::AssemblyFrame& f, const std::string& measure,
               vtk::PolyData* d) {
  d->add_field_data("TimeValue", f.reached);
  d->add_field_data(measure, f.reached);
  d->add_field_data(measure + "_target", f.target);
  d->add_field_data("time", f.time);
  d->add_field_data("step", static_cast<double>(f.step));
}

void push3(std::vector<double>* v, dem::Vec2 a) {
  v->insert(v->end(), {a.x, a.y, 0.0});
}

// A 2D tensor as VTK's 3 x 3, row by row, the z row and column zero.
void push9(std::vector<double>* v, const dem::Tensor2& t) {
  v->insert(v->end(), {t.xx, t.xy, 0.0, t.yx, t.yy, 0.0, 0.0, 0.0, 0.0});
}

void create_folder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec)
    throw OutputError("cannot create " + folder.string() + ": " + ec.message());
}

std::string frame_file(const char* kind, std::size_t index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%03zu.vtp", kind, index);
  return name;
}

}  // namespace

std::vector<double> vtk_frame_targets(const Case& c) {
  const Selection& s = c.get_selection("output.vtk");
  if (s.all) return c.get_doubles("output.snapshots");
  return s.at;
}

vtk::PolyData particles_polydata(const dem::AssemblyFrame& f,
                                 const std::string& measure) {
  vtk::PolyData d;
  std::vector<std::int32_t> id, coordination;
  std::vector<double> velocity, angular_velocity, angle, rotation, displacement,
      area, stress, mean_stress;
  std::vector<std::int32_t> ring;
  for (const dem::FrameParticle& p : f.particles) {
    ring.clear();
    for (const dem::Vec2& v : p.outline) ring.push_back(d.add_point(v.x, v.y));
    d.add_polygon(ring);
    id.push_back(p.id);
    coordination.push_back(p.coordination);
    push3(&velocity, p.velocity);
    angular_velocity.push_back(p.angular_velocity);
    angle.push_back(p.angle);
    rotation.push_back(p.rotation);
    push3(&displacement, p.displacement);
    area.push_back(p.area);
    push9(&stress, p.stress);
    mean_stress.push_back(0.5 * (p.stress.xx + p.stress.yy));
  }
  d.add_cell_data("id", std::move(id));
  d.add_cell_data("velocity", 3, std::move(velocity));
  d.add_cell_data("angular_velocity", 1, std::move(angular_velocity));
  d.add_cell_data("angle", 1, std::move(angle));
  d.add_cell_data("rotation", 1, std::move(rotation));
  d.add_cell_data("displacement", 3, std::move(displacement));
  d.add_cell_data("area", 1, std::move(area));
  d.add_cell_data("stress", 9, std::move(stress));
  d.add_cell_data("mean_stress", 1, std::move(mean_stress));
  d.add_cell_data("coordination", std::move(coordination));
  add_clock(f, measure, &d);
  return d;
}

vtk::PolyData contacts_polydata(const dem::AssemblyFrame& f,
                                const std::string& measure) {
  vtk::PolyData d;
  std::vector<std::int32_t> a, b, state;
  std::vector<double> normal_force, tangent_force, force, normal, friction,
      mobilised;
  for (const dem::FrameContact& c : f.contacts) {
    d.add_line(d.add_point(c.from.x, c.from.y), d.add_point(c.to.x, c.to.y));
    a.push_back(c.a);
    b.push_back(c.b);
    state.push_back(static_cast<std::int32_t>(c.state));
    normal_force.push_back(c.normal_force);
    tangent_force.push_back(c.tangent_force);
    // The force on b from a: N along the normal, T along (n.y, -n.x).
    const dem::Vec2 t{c.normal.y, -c.normal.x};
    push3(&force, c.normal_force * c.normal + c.tangent_force * t);
    push3(&normal, c.normal);
    friction.push_back(c.friction);
    // |T| / (mu N): 1 at the friction limit (a smooth contact always is),
    // 0 for an open contact.
    const double limit = c.friction * c.normal_force;
    mobilised.push_back(!(c.normal_force > 0.0) ? 0.0
                        : limit > 0.0 ? std::abs(c.tangent_force) / limit
                                      : 1.0);
  }
  d.add_cell_data("body_a", std::move(a));
  d.add_cell_data("body_b", std::move(b));
  d.add_cell_data("normal_force", 1, std::move(normal_force));
  d.add_cell_data("tangent_force", 1, std::move(tangent_force));
  d.add_cell_data("force", 3, std::move(force));
  d.add_cell_data("normal", 3, std::move(normal));
  d.add_cell_data("friction", 1, std::move(friction));
  d.add_cell_data("mobilised_friction", 1, std::move(mobilised));
  d.add_cell_data("state", std::move(state));
  add_clock(f, measure, &d);
  return d;
}

vtk::PolyData boundaries_polydata(const dem::AssemblyFrame& f,
                                  const std::string& measure) {
  vtk::PolyData d;
  std::vector<std::int32_t> code, ring;
  std::vector<double> velocity, force;
  for (const dem::FrameBoundary& b : f.boundaries)
    for (const std::vector<dem::Vec2>& outline : b.outlines) {
      ring.clear();
      for (const dem::Vec2& v : outline) ring.push_back(d.add_point(v.x, v.y));
      if (ring.size() == 2)
        d.add_line(ring[0], ring[1]);
      else
        d.add_polygon(ring);
      code.push_back(b.code);
      push3(&velocity, b.velocity);
      push3(&force, b.force);
    }
  d.add_cell_data("code", std::move(code));
  d.add_cell_data("velocity", 3, std::move(velocity));
  d.add_cell_data("force", 3, std::move(force));
  add_clock(f, measure, &d);
  return d;
}

DemVtkSeries::DemVtkSeries(fs::path dir, std::string scene, std::string measure)
    : dir_(std::move(dir)),
      scene_(std::move(scene)),
      measure_(std::move(measure)) {}

void DemVtkSeries::write(const dem::AssemblyFrame& f) {
  if (!frames_.empty() && frames_.back().step == f.step) {
    frames_.back().targets.push_back(f.target);
    return;
  }
  const fs::path folder = dir_ / "vtk";
  create_folder(folder);
  Written w{{f.target}, f.reached, f.time, f.step, {}};
  const std::size_t index = frames_.size();
  const vtk::PolyData data[] = {particles_polydata(f, measure_),
                                contacts_polydata(f, measure_),
                                boundaries_polydata(f, measure_)};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string name = frame_file(kKinds[k], index);
    vtk::write_polydata(folder / name, data[k]);
    w.files.push_back("vtk/" + name);
  }
  frames_.push_back(std::move(w));
  finish();
}

void DemVtkSeries::finish() const {
  const fs::path folder = dir_ / "vtk";
  create_folder(folder);
  const std::string comment =
      "rampart " + scene_ + ": timestep = " + measure_ +
      " of each frame (the simulated time since the test started is the "
      "files' field data 'time', in s)";
  std::vector<vtk::CollectionEntry> all;
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<vtk::CollectionEntry> one;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const std::string file = frame_file(kKinds[k], i);
      all.push_back({frames_[i].reached, static_cast<int>(k), kKinds[k], file});
      one.push_back({frames_[i].reached, 0, kKinds[k], file});
    }
    vtk::write_collection(folder / (std::string(kKinds[k]) + ".pvd"), one,
                          comment);
  }
  vtk::write_collection(folder / (scene_ + ".pvd"), all, comment);
}

nlohmann::json DemVtkSeries::summary() const {
  nlohmann::json frames = nlohmann::json::array();
  for (const Written& w : frames_)
    frames.push_back({{"targets", w.targets},
                      {measure_, w.reached},
                      {"time", w.time},
                      {"step", w.step},
                      {"files", w.files}});
  nlohmann::json collections = {"vtk/" + scene_ + ".pvd"};
  for (const char* kind : kKinds)
    collections.push_back("vtk/" + std::string(kind) + ".pvd");
  return {{"collection", "vtk/" + scene_ + ".pvd"},
          {"collections", collections},
          {"timestep", measure_},
          {"frames", frames}};
}

}  // namespace rampart::compare
