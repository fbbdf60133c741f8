// The packing types every model reads: a tessellation of a rectangle into
// convex cells with their adjacency, and a free list of particles.
#pragma once

#include <string>
#include <vector>

#include "rampart/packing/geometry.hpp"

namespace rampart::packing {

// Two cells that share an edge. The segment is stored once, in the order
// it runs along cell `a` (counter-clockwise); in cell `b` it runs the
// other way. edge_a / edge_b index the edge (vertex i -> i+1) in each cell.
struct Contact {
  int a = -1;
  int b = -1;
  int edge_a = -1;
  int edge_b = -1;
  Vec2 p;
  Vec2 q;
  double length() const { return distance(p, q); }
};

// A tessellation-derived packing. Cells are indexed like their seeds.
// After chamfering or skin shrinking, `cells` hold the particle shapes
// while `contacts` keep the segments of the underlying tessellation.
struct Packing {
  Rect domain;
  std::vector<Vec2> seeds;
  std::vector<ConvexPolygon> cells;
  std::vector<Contact> contacts;
  double chamfer = 0.0;  // corner-cut fraction applied (0 = void-free)
  double skin = 0.0;     // inward offset applied, m

  double cell_area_sum() const;
  // Cells adjacent to cell i (from `contacts`).
  std::vector<std::vector<int>> neighbour_lists() const;
};

enum class ShapeKind { kDisc, kPolygon };

// A particle shape in its own frame: the polygon's centroid (or the disc
// centre) is at the origin.
struct ParticleShape {
  ShapeKind kind = ShapeKind::kPolygon;
  double radius = 0.0;    // disc radius, m
  ConvexPolygon polygon;  // polygon vertices about the centroid, CCW

  double area() const;
};

struct Particle {
  int id = 0;
  ParticleShape shape;
  Vec2 position;       // world position of the shape's origin, m
  double angle = 0.0;  // rotation of the shape, rad

  // The polygon in world coordinates (empty for discs).
  ConvexPolygon world_polygon() const;
};

using ParticleList = std::vector<Particle>;

// The cells of a packing as particles (ids = cell indices).
ParticleList particles_from_cells(const Packing& packing);

// Mean over the particles of the equivalent diameter sqrt(4 A / pi), the
// size of an irregular particle (Li 2020, ch. 4); 0 for an empty list.
double mean_equivalent_diameter(const ParticleList& particles);
// Mean particle area, m2; 0 for an empty list.
double mean_particle_area(const ParticleList& particles);

}  // namespace rampart::packing
