// The retaining-wall scene (Li 2020, ch. 7) as a rigid-block problem on an
// in-situ packing: the packing's cells are the blocks, its domain the
// backfill, with the same placement as the DEM scene (dem::WallBackfill):
// the wall is the domain's left side, the base its bottom, a fixed right
// wall, a free top. Condition A: the wall covers the whole left side.
// Condition B: it starts `raise` above the base and a fixed edge with the
// base friction covers the left side below it.
//
// The wall is the driven body, translating horizontally at unit speed
// (into the backfill when passive, away from it when active); its vertical
// force and moment are whatever the driver supplies. K = 2 P / (gamma H^2)
// with P the horizontal wall force, H the retained height (domain height
// minus the raise) and gamma the bulk unit weight rho_s g x solid area /
// domain area, as the DEM's eq 7.7 uses the solid density and the void
// ratio.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/dlo/blocks.hpp"
#include "rampart/dlo/scenes.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dlo {

struct BlockWallOptions {
  char condition = 'A';  // 'A' | 'B'
  WallMode mode = WallMode::kPassive;
  double friction = 0.4663;            // block-block interfaces, mu
  double cohesion = 0.0;               // Pa, block-block interfaces
  double wall_friction = 0.0;          // tan(delta_w), the wall's interface
  double base_friction = -1.0;         // base and the B edge; < 0: friction
  double right_friction = -1.0;        // right wall; < 0: friction
  double unit_weight = 2660.0 * 9.81;  // rho_s g of the blocks, N/m3
  // Condition B: wall base above the base, m; < 0: 5 x the mean
  // equivalent diameter of the cells (the DEM's 5 particle sizes).
  double raise = -1.0;
  double surcharge = 0.0;  // Pa, dead load on the top edges

  bool validate(Invalid* why = nullptr) const;
};

struct BlockWallGeometry {
  double retained_height = 0.0;   // H, m
  double raise = 0.0;             // m (0 in condition A)
  double particle_size = 0.0;     // mean equivalent diameter, m
  double bulk_unit_weight = 0.0;  // gamma, N/m3
  int wall_contacts = 0;          // interfaces with the wall
  int block_interfaces = 0;       // block-block interfaces kept
  int dropped_interfaces = 0;     // tessellation contacts with no overlap left
};

// The geometry's part of summary.json, under the field names.
void to_json(nlohmann::json& j, const BlockWallGeometry& g);

// Builds the problem. Each tessellation contact becomes an interface over
// the part both cells still share (the overlap of their facing edges
// projected on the tessellation segment: the middle of it after a chamfer,
// all of it after a skin offset); cells' edges on the domain sides become
// wall, base and right-wall interfaces. False, with `why` (an options
// field, or "packing" / "raise" for a packing that gives no wall problem:
// no cells, no retained height, no cell against the wall), and *problem
// untouched, when it cannot be built.
bool block_wall_problem(const packing::Packing& packing,
                        const BlockWallOptions& options, BlockProblem* problem,
                        BlockWallGeometry* geometry = nullptr,
                        Invalid* why = nullptr);

// K from the load factor: 2 lambda / (gamma H^2).
double block_wall_K(double lambda, const BlockWallGeometry& geometry);

}  // namespace rampart::dlo
