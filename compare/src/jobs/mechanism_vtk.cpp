#include "jobs/mechanism_vtk.hpp"

#include <cmath>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "rampart/compare/core/output.hpp"
#include "rampart/dlo/mechanism.hpp"

namespace rampart::compare {
namespace {

namespace fs = std::filesystem;

void push3(std::vector<double>* v, packing::Vec2 a) {
  v->insert(v->end(), {a.x, a.y, 0.0});
}

// The cohesion a line dissipates with: the soil's inside it, the
// interface's adhesion on a boundary edge (none on a smooth symmetry
// plane), as the LP prices it (layout.cpp).
double line_cohesion(const dlo::Problem& p, const dlo::DloLine& l) {
  if (l.edge < 0) return p.soil.cohesion;
  const dlo::BoundaryEdge& e = p.edges[static_cast<std::size_t>(l.edge)];
  return e.kind == dlo::EdgeKind::kSymmetry ? 0.0 : e.interface.adhesion;
}

fs::path vtk_folder(const fs::path& dir) {
  const fs::path folder = dir / "vtk";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec)
    throw OutputError("cannot create " + folder.string() + ": " + ec.message());
  return folder;
}

}  // namespace

vtk::PolyData dlo_mechanism_polydata(const dlo::Problem& p,
                                     const dlo::DloResult& r) {
  vtk::PolyData d;
  std::vector<std::int32_t> edge;
  std::vector<double> shear, normal, jump, jump_size, length, dissipation;
  for (const dlo::DloLine& l : r.mechanism) {
    d.add_line(d.add_point(l.a.x, l.a.y), d.add_point(l.b.x, l.b.y));
    edge.push_back(l.edge);
    shear.push_back(l.shear);
    normal.push_back(l.normal);
    push3(&jump, dlo::jump_of(l));
    jump_size.push_back(std::hypot(l.shear, l.normal));
    const double len = packing::distance(l.a, l.b);
    length.push_back(len);
    // Associated flow: the friction's work on a line equals the work its
    // dilation does against the normal stress, so a Mohr-Coulomb line
    // dissipates c l |s|.
    dissipation.push_back(line_cohesion(p, l) * len * std::abs(l.shear));
  }
  d.add_cell_data("shear_jump", 1, std::move(shear));
  d.add_cell_data("normal_jump", 1, std::move(normal));
  d.add_cell_data("jump", 3, std::move(jump));
  d.add_cell_data("jump_magnitude", 1, std::move(jump_size));
  d.add_cell_data("length", 1, std::move(length));
  d.add_cell_data("dissipation", 1, std::move(dissipation));
  d.add_cell_data("edge", std::move(edge));
  d.add_field_data("block_force", r.block_force);
  return d;
}

vtk::PolyData dlo_domain_polydata(const dlo::Problem& p) {
  vtk::PolyData d;
  std::vector<std::int32_t> ids;
  for (const packing::Vec2& v : p.vertices)
    ids.push_back(d.add_point(v.x, v.y));
  // The boundary edges (kind 0 free, 1 fixed, 2 symmetry, 3 moving), then
  // the soil inside them (kind -1).
  std::vector<std::int32_t> kind, edge;
  const std::size_t n = ids.size();
  for (std::size_t k = 0; k < n; ++k) {
    d.add_line(ids[k], ids[(k + 1) % n]);
    kind.push_back(static_cast<std::int32_t>(p.edges[k].kind));
    edge.push_back(static_cast<std::int32_t>(k));
  }
  d.add_polygon(ids);
  kind.push_back(-1);
  edge.push_back(-1);
  d.add_cell_data("kind", std::move(kind));
  d.add_cell_data("edge", std::move(edge));
  return d;
}

vtk::PolyData blocks_polydata(const dlo::BlockProblem& p,
                              const dlo::BlockResult& r) {
  vtk::PolyData d;
  std::vector<std::int32_t> id, ring;
  std::vector<double> velocity, speed, spin;
  for (std::size_t b = 0; b < p.blocks.size(); ++b) {
    ring.clear();
    for (const packing::Vec2& v : p.blocks[b].vertices())
      ring.push_back(d.add_point(v.x, v.y));
    d.add_polygon(ring);
    id.push_back(static_cast<std::int32_t>(b));
    const dlo::BlockMotion m =
        b < r.motion.size() ? r.motion[b] : dlo::BlockMotion{};
    push3(&velocity, m.velocity);
    speed.push_back(std::hypot(m.velocity.x, m.velocity.y));
    spin.push_back(m.spin);
  }
  d.add_cell_data("id", std::move(id));
  d.add_cell_data("velocity", 3, std::move(velocity));
  d.add_cell_data("speed", 1, std::move(speed));
  d.add_cell_data("spin", 1, std::move(spin));
  d.add_field_data("lambda", r.lambda);
  return d;
}

vtk::PolyData interfaces_polydata(const dlo::BlockProblem& p,
                                  const dlo::BlockResult& r) {
  vtk::PolyData d;
  std::vector<std::int32_t> a, b;
  std::vector<double> normal_force, shear_force, opening, sliding;
  for (std::size_t i = 0; i < p.interfaces.size(); ++i) {
    const dlo::BlockInterface& f = p.interfaces[i];
    d.add_line(d.add_point(f.p.x, f.p.y), d.add_point(f.q.x, f.q.y));
    a.push_back(f.a);
    b.push_back(f.b);
    const dlo::InterfaceResult res =
        i < r.interfaces.size() ? r.interfaces[i] : dlo::InterfaceResult{};
    normal_force.push_back(res.normal_force);
    shear_force.push_back(res.shear_force);
    opening.push_back(res.opening);
    sliding.push_back(res.sliding);
  }
  d.add_cell_data("block_a", std::move(a));
  d.add_cell_data("block_b", std::move(b));
  d.add_cell_data("normal_force", 1, std::move(normal_force));
  d.add_cell_data("shear_force", 1, std::move(shear_force));
  d.add_cell_data("opening", 1, std::move(opening));
  d.add_cell_data("sliding", 1, std::move(sliding));
  return d;
}

nlohmann::json write_dlo_vtk(const fs::path& dir, const dlo::Problem& p,
                             const dlo::DloResult& r) {
  const fs::path folder = vtk_folder(dir);
  vtk::write_polydata(folder / "mechanism.vtp", dlo_mechanism_polydata(p, r));
  vtk::write_polydata(folder / "domain.vtp", dlo_domain_polydata(p));
  return {{"files", {"vtk/mechanism.vtp", "vtk/domain.vtp"}}};
}

nlohmann::json write_blocks_vtk(const fs::path& dir, const dlo::BlockProblem& p,
                                const dlo::BlockResult& r) {
  const fs::path folder = vtk_folder(dir);
  vtk::write_polydata(folder / "blocks.vtp", blocks_polydata(p, r));
  vtk::write_polydata(folder / "interfaces.vtp", interfaces_polydata(p, r));
  return {{"files", {"vtk/blocks.vtp", "vtk/interfaces.vtp"}}};
}

}  // namespace rampart::compare
