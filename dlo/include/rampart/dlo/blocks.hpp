// Rigid-block limit analysis (discrete form; Li 2020, ch. 7): rigid convex
// blocks in contact along straight interfaces, Mohr–Coulomb with a
// tension cut-off at every interface, self-weight, and one load factor.
//
// Static LP (the primal), with forces at both end points of every
// interface:
//   unknowns  per contact point two non-negative multipliers of the
//             friction-cone edges g± = n ± mu t (n into block a, t its
//             tangent), so N = a + b >= 0 and |T| = mu |a - b| <= mu N
//             with no extra rows; with cohesion two more, of force
//             +-C t (C = c x half the interface length) with their sum
//             <= 1 (one row per point); the load factor lambda, free
//   rows      equilibrium of every block: Fx, Fy and the moment about its
//             centroid (3 per block); the driven body along its motion
//             (1 row); cohesion caps
//   objective maximise lambda (collapse, passive), or minimise it (the
//             least holding force, active)
// The LP dual is the kinematic problem: the row multipliers are the block
// velocities (u, v, omega) of the collapse mechanism, with associated
// flow (an interface opens by at least mu |slip|). Without cohesion no
// energy is dissipated and lambda is the work done against the loads.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/dlo/lp.hpp"
#include "rampart/packing/geometry.hpp"

namespace rampart::dlo {

using packing::ConvexPolygon;
using packing::Vec2;

// Bodies that are not blocks.
inline constexpr int kGroundBody = -1;  // fixed supports, at rest
inline constexpr int kDrivenBody = -2;  // the wall: prescribed translation

// A straight contact between block `a` and body `b` (a block, the ground
// or the driven body). Forces act at p and q.
struct BlockInterface {
  int a = -1;
  int b = kGroundBody;
  Vec2 p, q;
  Vec2 normal{0, 1};    // unit; compression pushes block a along it
  double friction = 0;  // mu = tan(phi_interface), >= 0
  double cohesion = 0;  // Pa: shear strength at zero normal force
};

// A force on a block at a point (N/m); dead loads are fixed, live loads
// are multiplied by the load factor.
struct BlockLoad {
  int block = 0;
  Vec2 force;
  Vec2 point;
};

struct BlockProblem {
  std::vector<ConvexPolygon> blocks;  // counter-clockwise, world frame
  double unit_weight = 1.0;           // N/m3; weight acts at each centroid
  std::vector<BlockInterface> interfaces;
  std::vector<BlockLoad> dead_loads;
  std::vector<BlockLoad> live_loads;
  // The driven body (a wall) pushes the blocks along this unit direction
  // and lambda includes that push; in the mechanism the body moves along
  // it when maximising (passive) and against it when minimising (active:
  // the wall backs away). Unused without driven interfaces.
  Vec2 driven_direction{1, 0};
  // true: the largest lambda with equilibrium (collapse under the load);
  // false: the smallest (the least force that holds the blocks up).
  bool maximise = true;

  bool validate(Invalid* why = nullptr) const;
};

// A problem's part of summary.json, its size: blocks, interfaces and
// contacts (a block-block interface once for each of its two blocks).
void to_json(nlohmann::json& j, const BlockProblem& p);

struct BlockSolveOptions {
  std::string solver = "ipm";  // ipm | glpk | ipopt
  double tolerance = 1e-9;
  double time_limit = 0.0;  // s; 0: none
  int max_iterations = 0;   // 0: the backend's default
  bool verbose = false;
};

struct BlockMotion {
  Vec2 velocity;      // of the centroid
  double spin = 0.0;  // rad per unit time, counter-clockwise
};

struct InterfaceResult {
  double normal_force = 0.0;  // sum over both points, N/m, >= 0
  double shear_force = 0.0;   // along t = (-n_y, n_x) on block a
  double opening = 0.0;       // relative normal velocity at the middle
  double sliding = 0.0;       // relative tangential velocity at the middle
};

struct BlockResult {
  // kInvalidProblem / kInvalidOptions: refused before any LP was built;
  // kInvalidModel: block_lp() built a model the backend refused (a bug).
  LpCall call = LpCall::kSolved;
  Invalid invalid;
  LpTermination termination = LpTermination::kNumericalFailure;
  std::string message;
  double lambda = 0.0;
  std::vector<BlockMotion> motion;          // per block (the dual)
  Vec2 driven_velocity;                     // of the driven body
  std::vector<InterfaceResult> interfaces;  // per interface
  int lp_rows = 0;
  int lp_columns = 0;
  int lp_iterations = 0;
  double seconds = 0.0;
  bool ok() const {
    return call == LpCall::kSolved && termination == LpTermination::kOptimal;
  }
};

// A solve's part of summary.json: lambda, lp_rows, lp_columns,
// lp_iterations, seconds, termination. The motion and the interfaces are
// block_mechanism_json's (block_mechanism.hpp).
void to_json(nlohmann::json& j, const BlockResult& r);

// The LP of a problem (exposed for tests and benchmarks); column 0 is
// lambda.
LpModel block_lp(const BlockProblem& problem);

// Solves the static LP and reads the mechanism from its dual. Infeasible
// (no equilibrium for any lambda: a block that cannot be supported) and
// unbounded (no mechanism: the load reaches a support without any
// interface yielding) are reported in `termination` with a message.
BlockResult solve_blocks(const BlockProblem& problem,
                         const BlockSolveOptions& options = {});

}  // namespace rampart::dlo
