// The plane-strain limit-analysis problem DLO solves: a convex polygonal
// soil domain whose boundary edges are free, fixed, symmetric or the
// moving rigid block, a Mohr-Coulomb soil with unit weight, and an
// optional surcharge on the free surface (Smith & Gilbert 2007).
#pragma once

#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/geometry.hpp"

namespace rampart::dlo {

using packing::Vec2;

enum class EdgeKind {
  kFree,      // ground surface: nothing on the other side
  kFixed,     // rigid, at rest, with its own interface strength
  kSymmetry,  // a fixed smooth plane: free slip, no opening, no dissipation
  kMoving,    // the rigid block given the prescribed unit velocity
};

// Strength of the interface between the soil and a boundary body.
struct Interface {
  double friction_deg = 0.0;  // interface friction angle, deg, in [0, 90)
  double adhesion = 0.0;      // Pa
  bool no_tension = false;    // the soil may leave the body without work
};

struct BoundaryEdge {
  EdgeKind kind = EdgeKind::kFree;
  Interface interface;
};

struct Soil {
  double friction_deg = 30.0;  // phi, deg, in (0, 90) (0 allowed with c > 0)
  double cohesion = 0.0;       // c, Pa
  double unit_weight = 1.0;    // gamma, N/m3
};

// vertices[k] -> vertices[k + 1] is boundary edge k; counter-clockwise.
struct Problem {
  std::vector<Vec2> vertices;
  std::vector<BoundaryEdge> edges;
  Soil soil;
  double surcharge = 0.0;     // Pa on every free edge (dead load)
  Vec2 block_velocity{1, 0};  // prescribed velocity of the moving block

  bool validate(Invalid* why = nullptr) const;
};

}  // namespace rampart::dlo
