// What the retaining-wall scene measures (Li 2020, ch. 7): one row per output
// interval of wall movement, the run's summary from those rows, and
// snapshots of particles and contacts at chosen movements. Plain structs,
// so writers (series.csv, summary.json) need nothing from Box2D or World.
//
// Definitions (the documented choices):
//  - H, the local backfill height: 15 vertical rays cast down over the
//    zone 4 particle sizes wide next to the wall face, at the centres of 15
//    equal strips; H = mean hit height - y_ref, where y_ref is the base of
//    the retained soil (condition A: the base, y = 0; condition B: the
//    wall base, 5 d above it). Rays hit the particle cores (skin excluded).
//  - P, T: the soil's force on the wall body from the recorded contacts
//    with particles on the wall face: the mean contact point within 2 cm
//    of the face and the particle's centre at or above the wall base
//    (condition B's wall bottom face and corner also touch the soil
//    beneath the wall base; those forces are left out). P = its horizontal
//    component towards the wall (>= 0 for a soil pressing on it), T = its
//    vertical component, signed so that T > 0 is the wall friction resisting
//    the soil's expected motion (upward on the wall in passive, soil heaving;
//    downward in active, soil settling). tan delta = T / P.
//  - e: void ratio inside the rectangle [wall face, wall face + 4 d] x
//    [y_ref, y_ref + H], from exact polygon/disc-rectangle areas.
//  - K = 2 P (1 + e) / (rho_s g H^2) (eq 7.7), g the gravity during the test;
//    K_mean the same with P_mean, the wall force averaged over the steps
//    since the previous row. The summary uses K_mean (and T_mean / P_mean),
//    so that a peak is not one step's force spike.
//  - global height: mean of ~3 rays per particle size across the width
//    between the wall face and the right wall; global void ratio inside
//    [wall face, W] x [0, global height].
//  - heave = H - H at d = 0.
//  - coordination = 2 N_c / N_p, N_c the particle-particle pairs carrying
//    a non-zero normal force (boundaries not counted).
//  - kinetic energy: translational + rotational of the particles only (the
//    heavy wall of condition A is excluded).
//  - inertial number I = gamma_dot d / sqrt(p / rho_s), gamma_dot = wall
//    speed / H0, p = rho_s g H0 / 2 the mean vertical stress over the
//    wall height (eq 5.2 applied to the wall).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "rampart/dem/body.hpp"

namespace rampart::dem {

struct WallRow {
  long step = 0;           // solver steps since the wall started moving
  double time = 0.0;       // s since the wall started moving
  double d = 0.0;          // m; wall movement
  double d_over_h = 0.0;   // d / H0 (H0 = local height at d = 0)
  double P = 0.0;          // N per m; normal (horizontal) soil force
  double T = 0.0;          // N per m; shear (vertical) soil force, see above
  double tan_delta = 0.0;  // T / P (0 when P = 0)
  double H = 0.0;          // m; local backfill height next to the wall
  double e = 0.0;          // local void ratio
  double K = 0.0;          // eq 7.7
  double global_height = 0.0;    // m, from the base
  double global_e = 0.0;         // global void ratio
  double heave = 0.0;            // m; H - H0
  double coordination = 0.0;     // mean particle-particle coordination
  double kinetic_energy = 0.0;   // J per m; particles only
  double inertial_number = 0.0;  // I
  int wall_contacts = 0;         // particles touching the wall
  // P, T and K averaged over the steps since the previous row (P, T above
  // are the last step's): a single step's wall force fluctuates by tens of
  // per cent in a small backfill. K_mean uses this row's e and H.
  double P_mean = 0.0;
  double T_mean = 0.0;
  double K_mean = 0.0;
};

// K by eq 7.7; 0 when H <= 0.
double earth_pressure_coefficient(double P, double e, double density,
                                  double gravity, double H);

// From the rows' K_mean and T_mean / P_mean (see above).
struct WallSummary {
  double K_peak = 0.0;  // largest K_mean over the rows
  double d_over_h_at_peak = 0.0;
  // The critical (final plateau) state: means over the rows of the last
  // 20 % of the wall travel (d >= 0.8 d_final), or of the settled windows
  // when the stop-when-settled rule ended the run.
  double K_critical = 0.0;
  double delta_critical_deg = 0.0;  // atan(mean tan delta), degrees
  double K_at_half_percent = 0.0;   // K at d/H = 0.005, interpolated; NaN if
                                    // the travel stops short of it
  double d_final = 0.0;             // m
  double d_over_h_final = 0.0;
  double H0 = 0.0;             // m; local height at d = 0
  double W = 0.0;              // m; backfill width
  double particle_size = 0.0;  // m; d, the mean particle size
  int particles = 0;
  long steps = 0;            // all solver steps of the run
  long motion_steps = 0;     // steps with the wall moving
  double seconds = 0.0;      // wall clock of the run
  double ms_per_step = 0.0;  // seconds * 1000 / steps
  // The wall's inertial number (see WallRow) and whether it is below the
  // quasi-static limit of Li (2020), eq 5.2: 1e-3.
  double inertial_number = 0.0;
  bool quasi_static = true;
  double wall_speed = 0.0;  // m/s, the speed the wall moved at
  // Stop-when-settled: whether the rule ended the run, and where.
  bool settled = false;
  double settled_at_d_over_h = 0.0;
};

// The summary's part of summary.json: K_peak, d_over_H_at_peak,
// K_critical, K_at_0.5pct (null when NaN), delta_mobilised_critical,
// particle_size, H0, W, d_over_H_final, particles, steps, motion_steps,
// seconds, ms_per_step, inertial_number, quasi_static, wall_speed. How the run
// stopped is stop_json's (wall_scene.hpp).
void to_json(nlohmann::json& j, const WallSummary& s);

// The K- and delta-parts of the summary from the rows (timing, counts and
// geometry are the scene's to fill). `window` = the final fraction of the
// travel the critical state averages over.
// `minimum` picks the smallest K_mean as the peak (active mode).
void summarise_rows(const std::vector<WallRow>& rows, WallSummary* summary,
                    double window = 0.2, bool minimum = false);

// The stop-when-settled rule. Over the rows with d > 0 (K_mean of each
// row is the mean over the steps since the previous one), the three
// consecutive windows (d/H - 3w, d/H - 2w], (.. - 2w, .. - w] and
// (.. - w, d/H] of the last row, each holding at least three rows and all
// after the peak (the largest K_mean so far; the smallest with
// `minimum`), have means K1, K2, K3 with max - min <= tolerance x their
// mean. A K still falling (or rising) by more than the tolerance over
// 3w, or swinging more than it between windows, keeps the wall moving.
bool k_settled(const std::vector<WallRow>& rows, double window,
               double tolerance, bool minimum = false);

// Boundary codes in snapshot contacts, where a particle id would be.
enum WallBoundary : int {
  kBoundaryBase = -1,
  kBoundaryRightWall = -2,
  kBoundaryWall = -3,    // the retaining wall (the body the soil touches)
  kBoundaryEdge = -4,    // condition B: the static edge under the wall
  kBoundaryPusher = -5,  // condition A: the kinematic body behind the wall
  kBoundaryOther = -6,
};

struct SnapshotParticle {
  int id = 0;             // packing particle id
  Vec2 position;          // m; particle pose origin (centroid)
  double angle = 0.0;     // rad
  double rotation = 0.0;  // rad; accumulated since the wall started
  Vec2 displacement;      // m; since the wall started
  Vec2 velocity;          // m/s of the centre of mass, at the snapshot
};

// Local void ratios on a grid of square cells over [wall face, W] x
// [0, top of the backfill] (condition B's soil under the wall, left of the
// face, is not covered), from exact particle-cell intersection areas.
// Row-major from the bottom left: cell (i, j) spans
// [x0 + i cell, x0 + (i + 1) cell] x [j cell, (j + 1) cell], the last
// column cut at W. A cell above the backfill's local surface (its top
// above the lowest of three rays cast down across its column) is NaN.
struct VoidRatioGrid {
  double x0 = 0.0, x1 = 0.0;  // m
  double cell = 0.0;          // m
  int nx = 0, ny = 0;
  std::vector<double> e;
};

struct SnapshotContact {
  int a = 0;  // particle id, or a WallBoundary code
  int b = 0;
  Vec2 normal;               // unit, from a to b
  double normal_force = 0;   // N per m
  double tangent_force = 0;  // N per m, along (normal.y, -normal.x)
  Vec2 point;                // m; mean of the contact points
};

struct WallSnapshot {
  double d_over_h_target = 0.0;             // the requested d/H
  WallRow row;                              // measurements at the snapshot
  std::vector<SnapshotParticle> particles;  // in packing id order
  std::vector<SnapshotContact> contacts;
  VoidRatioGrid void_ratio;
};

// snapshots.json (format "rampart.wall-snapshots", version 2): the
// snapshots in order, each with its d/H asked for and reached, K, the
// particles, the contacts and the void-ratio grid (NaN cells null);
// vectors as [x, y].
nlohmann::json wall_snapshots_json(const std::vector<WallSnapshot>& snapshots);
void to_json(nlohmann::json& j, const WallSnapshot& s);
void to_json(nlohmann::json& j, const SnapshotParticle& p);
void to_json(nlohmann::json& j, const SnapshotContact& c);
void to_json(nlohmann::json& j, const VoidRatioGrid& g);

}  // namespace rampart::dem
