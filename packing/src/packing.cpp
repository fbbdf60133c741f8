#include "rampart/packing/packing.hpp"

#include <cmath>
#include <numbers>

namespace rampart::packing {

double Packing::cell_area_sum() const {
  double s = 0.0;
  for (const ConvexPolygon& c : cells) s += c.area();
  return s;
}

std::vector<std::vector<int>> Packing::neighbour_lists() const {
  std::vector<std::vector<int>> n(cells.size());
  for (const Contact& c : contacts) {
    n[static_cast<std::size_t>(c.a)].push_back(c.b);
    n[static_cast<std::size_t>(c.b)].push_back(c.a);
  }
  return n;
}

double ParticleShape::area() const {
  return kind == ShapeKind::kDisc ? M_PI * radius * radius : polygon.area();
}

ConvexPolygon Particle::world_polygon() const {
  if (shape.kind == ShapeKind::kDisc) return {};
  return shape.polygon.rotated(angle).translated(position);
}

ParticleList particles_from_cells(const Packing& packing) {
  ParticleList out;
  out.reserve(packing.cells.size());
  for (std::size_t i = 0; i < packing.cells.size(); ++i) {
    const ConvexPolygon& cell = packing.cells[i];
    const Vec2 c = cell.centroid();
    Particle p;
    p.id = static_cast<int>(i);
    p.shape.kind = ShapeKind::kPolygon;
    p.shape.polygon = cell.translated({-c.x, -c.y});
    p.position = c;
    out.push_back(std::move(p));
  }
  return out;
}

double mean_equivalent_diameter(const ParticleList& particles) {
  double sum = 0.0;
  for (const Particle& p : particles)
    sum += std::sqrt(4.0 * p.shape.area() / std::numbers::pi);
  return particles.empty() ? 0.0 : sum / static_cast<double>(particles.size());
}

double mean_particle_area(const ParticleList& particles) {
  double sum = 0.0;
  for (const Particle& p : particles) sum += p.shape.area();
  return particles.empty() ? 0.0 : sum / static_cast<double>(particles.size());
}

}  // namespace rampart::packing
