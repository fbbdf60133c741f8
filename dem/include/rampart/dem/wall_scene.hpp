// The retaining-wall scene (Li 2020, ch. 7): a rigid vertical wall on the
// left of a granular backfill, translated horizontally into it (passive)
// or away from it (active), with P, T, H, e and K measured as it moves.
//
// Stages (WallScene::run; what each does: wall_scene_stages.cpp):
// build -> deposit -> trim -> ramp friction -> move wall -> summarise.
//
// Geometry: base top at y = 0, right wall face at x = W, wall face at
// x = 0 at the start. H = wall.height_particles x d is the retained height
// aimed for (condition A from the base; B from the wall base at 5 d, so
// the fill is H + 5 d deep); W = wall.width_ratio x H; d = the mean
// bounding-circle diameter of the particles. Deposition aims at a fill of
// depth + 1.5 d before the trim, from the particle area and an assumed
// solid fraction of 0.8 (+5 %); the measured H is what K uses.
//
// Status is separate from outcome: the result carries a RunStatus
// (kCompleted, kStepLimit, kBlowUp, kInvalidInput) and whatever rows were
// measured before it stopped; a blow-up should make a CLI exit with 3.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/dem/frame.hpp"
#include "rampart/dem/run_status.hpp"
#include "rampart/dem/scene_options.hpp"
#include "rampart/dem/stage_cost.hpp"
#include "rampart/dem/wall_measurements.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/packing.hpp"
#include "rampart/packing/shapes.hpp"

namespace rampart::dem {

enum class WallMode { kPassive, kActive };
enum class WallCondition { kA, kB };
const char* wall_mode_name(WallMode mode);         // "passive" | "active"
const char* wall_condition_name(WallCondition c);  // "A" | "B"
bool parse_wall_mode(const std::string& name, WallMode* mode);
bool parse_wall_condition(const std::string& name, WallCondition* c);

// Field names follow the case-file keys: options.wall.travel_dH is
// `wall.travel_dH`, options.dem.dt is `dem.dt`, and so on.
struct WallSceneOptions {
  std::uint64_t seed = 1;  // scene.seed: shapes and deposition derive from it

  struct Wall {
    WallMode mode = WallMode::kPassive;           // passive | active
    WallCondition condition = WallCondition::kB;  // A | B
    double height_particles = 20;  // retained height in particle sizes, >= 2
    double width_ratio = 4.0;      // W / H; 4 passive, 1.5 active; >= 0.5
    double friction = 0.0;         // tan delta_w, [0, 1]
    double velocity = 0.006;       // m/s, (0, 0.1]; travel within max_steps
    // > 0: the speed is set when the motion starts from this target
    // inertial number on the deposited backfill (inertial_number.hpp; its
    // H0 and d), and `velocity` is only the estimate the step cap uses.
    double inertial_number = 0.0;
    // The wall's final displacement over the retained height measured
    // when the motion starts, d/H, [1e-5, 2]; 1 passive, 0.003 active.
    double travel_dH = 1.0;
  } wall;

  // When the wall stops: after the whole travel, or as soon as K has
  // settled (k_settled in wall_measurements.hpp: three consecutive
  // windows of `window` d/H after the peak whose mean K agree within
  // `tolerance`), the travel then being only the cap. A settled run's
  // K_critical is the mean over those three windows.
  struct Stop {
    bool when_settled = false;
    double window = 0.05;    // d/H, (0, 1]
    double tolerance = 0.1;  // relative spread of the three means, (0, 1]
  } stop;

  // Shared with the biaxial scene (scene_options.hpp).
  using Particles = SceneParticles;
  using Packing = ScenePacking;
  using Dem = SceneDem;
  Particles particles;
  Packing packing;
  Dem dem;  // gravity: during deposition and the test

  RampOptions ramp;  // friction ramp: 10 changes, 30 steps between

  struct Output {
    double interval = 0.001;  // d/H between rows, > 0
    std::vector<double> snapshots = {0.005, 0.02, 0.1};  // d/H, >= 0
    double void_ratio_cell = 2.0;  // particle sizes; snapshot grid cells
  } output;

  // Caps on the wall's motion (scene_options.hpp).
  using Limits = SceneLimits;
  Limits limits;

  bool validate(Invalid* why = nullptr) const;
  // The shape options of the generated particles (seed = scene seed).
  packing::ShapeOptions shape_options() const;
};

// A backfill given instead of generated shapes (scene_options.hpp).
// Deposited: make as many as wall_deposit_count asks for. In situ: W =
// the domain width; the retained height is the domain height (A) or the
// domain height minus 5 d (B); wall_in_situ_domain gives the domain the
// options describe.
using WallBackfill = SceneBackfill;

// The number of particles of mean size d (m) and mean area (m2) the
// scene deposits: the fill (wall base in B, retained height and the trim
// allowance of 1.5 d) over the width W at an assumed solid fraction of
// 0.8, plus 5 %.
// At most this many output.snapshots (each is a full copy of the
// assembly; a study of a run takes a few dozen).
inline constexpr std::size_t kMaxSnapshots = 200;

// The deposited and trimmed fill stands about this many particle sizes
// above the nominal retained height: the H0 the scene measures when the
// wall starts to move, less height_particles x d, was 1.14 d on the
// 20-size dodecagon wall and 1.4 d on a 6-size one.
inline constexpr double kMeasuredHeightExcessSizes = 1.25;

// The solver steps the wall's whole travel takes, travel_dH x H0 /
// (velocity x dt), H0 estimated as (height_particles +
// kMeasuredHeightExcessSizes) x particles.size (a guard and an estimate:
// the scene moves the wall travel_dH x the H0 it measures), and whether
// they fit in limits.max_steps.
double wall_travel_steps(const WallSceneOptions& options);
bool wall_travel_fits(const WallSceneOptions& options);

int wall_deposit_count(const WallSceneOptions& options, double d,
                       double mean_area);
// The generated shapes the scene deposits when no backfill is given
// (wall_deposit_count of its own shape sample; cheap: no World is built).
int wall_generated_particles(const WallSceneOptions& options);
// The domain an in-situ packing of cells of size d fills: W wide and
// (retained height + wall base in B) high, lower-left corner at (0, 0).
packing::Rect wall_in_situ_domain(const WallSceneOptions& options, double d);

struct WallResult {
  RunStatus status;  // how the run ended; rows hold what was measured
  std::vector<WallRow> rows;
  std::vector<WallSnapshot> snapshots;
  WallSummary summary;
  std::uint64_t final_hash = 0;   // World::state_hash() at the end
  std::vector<StageCost> stages;  // build, deposit, trim, ramp, motion
};

// A result's part of summary.json: the summary's fields, state_hash (a
// decimal string: JSON numbers lose 64-bit integers) and termination.
// The rows are series.csv, the snapshots wall_snapshots_json.
void to_json(nlohmann::json& j, const WallResult& r);

// summary.json's "stop": the rule (travel | settled) and, for settled,
// its window, tolerance, criterion, whether it held and the d/H the wall
// stopped at.
nlohmann::json stop_json(const WallSceneOptions::Stop& stop,
                         const WallSummary& summary);

// The scene with its World, for callers (and tests) that look inside.
class WallScene {
 public:
  explicit WallScene(const WallSceneOptions& options,
                     std::optional<WallBackfill> backfill = std::nullopt);
  ~WallScene();
  WallScene(const WallScene&) = delete;
  WallScene& operator=(const WallScene&) = delete;

  // Called after every series row while the wall moves, with the fraction
  // of the travel done (for progress reports; it must not touch the scene).
  using Progress = std::function<void(const WallRow& row, double fraction)>;
  void set_progress(Progress progress) { progress_ = std::move(progress); }

  // Hands `observer` a frame of the assembly (frame.hpp) for each of
  // `targets` (d/H; sorted, repeats dropped) at the first row at or past
  // it, as snapshots are taken. Frames are handed over, not kept, so any
  // number costs no memory; the observer may write files but must not
  // touch the scene.
  using FrameObserver = std::function<void(const AssemblyFrame&)>;
  void set_frames(std::vector<double> targets, FrameObserver observer);

  // All stages; stops at the first failing one.
  WallResult run();

  // Stages, in order (each returns the stage's status).
  RunStatus build();
  RunStatus deposit();
  RunStatus trim();
  RunStatus ramp_friction();
  RunStatus move_wall();
  void summarise();

  const World& world() const;
  const WallSceneOptions& options() const { return options_; }
  const WallResult& result() const { return result_; }
  // The body the soil touches (condition A: the heavy dynamic wall).
  BodyId wall_body() const { return wall_; }
  double particle_size() const { return d_; }  // m
  double width() const { return W_; }          // m
  double wall_base() const { return y_ref_; }  // m; y of the retained base
  double wall_face() const;                    // m; current x of the face
  // The measurement row of the current state (d from the start of motion).
  WallRow measure() const;
  // The assembly now; its clock (step, time, d/H) is the caller's to set.
  AssemblyFrame frame() const;

 private:
  Progress progress_;
  std::vector<double> frame_targets_;
  FrameObserver frame_observer_;
  WallSceneOptions options_;
  std::optional<WallBackfill> backfill_;
  std::unique_ptr<World> world_;
  packing::ParticleList particles_;  // shapes, indexed by packing id order
  std::vector<int> shape_index_;     // packing id -> index in particles_
  WallResult result_;
  double d_ = 1.0, W_ = 0.0, y_ref_ = 0.0, top_ = 0.0;
  double wall_half_width_ = 0.5, face0_ = 0.0, H0_ = 0.0, H_nominal_ = 0.0;
  double speed_ = 0.0;  // the wall's speed in the motion, m/s
  BodyId base_ = kNoBody, right_ = kNoBody, left_ = kNoBody;
  BodyId wall_ = kNoBody, pusher_ = kNoBody, edge_ = kNoBody;
  long motion_steps_ = 0;
  double settled_at_ = 0.0;  // d/H where the settle rule stopped the wall
  double seconds_ = 0.0;
  std::vector<Vec2> start_position_;  // per packing index, at motion start
  std::vector<double> start_angle_;

  // (P, T) of the last step (see wall_measurements.hpp) and the number of
  // particles touching the wall.
  Vec2 wall_force(int* touching) const;
  WallSnapshot snapshot(double target) const;
  VoidRatioGrid void_ratio_grid() const;
  // The particles (current poses) whose bounding circles reach `region`.
  packing::ParticleList current_particles(const packing::Rect& region) const;
  int contact_code(BodyId body) const;
  bool in_situ() const;  // an in-situ backfill: placed, not deposited
  RunStatus add_retaining_wall();
  RunStatus fail(Termination kind, std::string message);
};

// Convenience: WallScene(options, backfill).run().
WallResult run_wall_scene(const WallSceneOptions& options,
                          std::optional<WallBackfill> backfill = std::nullopt);

}  // namespace rampart::dem
