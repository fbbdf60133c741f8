// Voronoi tessellation confined to a rectangle (Li 2020, ch. 4).
//
// Stages: check the seeds -> Delaunay of the seeds -> merge coincident
// seeds -> mirror the seeds whose cells reach past an edge -> Delaunay of
// seeds and mirrors -> Voronoi vertices (shared, snapped to the edges,
// near-coincident ones merged) -> cells and contacts.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "rampart/packing/packing.hpp"

namespace rampart::packing {

struct TessellationOptions {
  // Seeds, and Voronoi vertices, closer than this fraction of the domain
  // diagonal are merged: coincident seeds into one cell, co-circular
  // seeds' zero-length Voronoi edges into one vertex.
  double merge_tolerance = 1e-9;
  // Seeds closer than this fraction of the diagonal to an edge (or on it)
  // are moved inward to this distance so their mirror images stay distinct.
  double boundary_clearance = 1e-7;
  // m; Voronoi edges shorter than this collapse, their end points merging
  // into one vertex of every cell around them (so the tiling stays exact).
  // Box2D welds polygon vertices closer than 0.0025 m, so in-situ packings
  // for the DEM use e.g. 0.003. 0: only the relative merge above.
  double min_edge = 0.0;
};

struct TessellationReport {
  bool ok = true;
  std::string error;  // set when !ok
  // The option the failure is due to ("min_edge"), so a caller can blame
  // the input that set it; empty when the seeds themselves are at fault.
  std::string option;
  int merged_seeds = 0;  // seeds dropped as coincident with an earlier one
  int moved_seeds = 0;   // seeds moved off the boundary
  int mirror_seeds = 0;  // mirror images used to close boundary cells
};

// What summary.json tells of the seeds: merged and moved_off_boundary (ok
// and error are the caller's to act on; the mirror images are the
// tessellation's own).
void to_json(nlohmann::json& j, const TessellationReport& r);

// Cells tile `domain` exactly (areas sum to its area up to rounding);
// every shared edge is the same pair of points in both cells. Seeds must
// lie inside the domain (within the clearance). On failure the report
// says why and the packing is empty.
Packing tessellate(const Rect& domain, const std::vector<Vec2>& seeds,
                   const TessellationOptions& options = {},
                   TessellationReport* report = nullptr);

}  // namespace rampart::packing
