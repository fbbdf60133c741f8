// DEM engine benchmark: ms per Box2D step against particle count for
// discs, dodecagons (two fixtures each) and Voronoi particles, and what
// the contact record adds. Prints a table; decides nothing.
//
// Scenes (--scene):
//   bed     (default) a bed of fixed depth, 20 rows of a square lattice of
//           spacing 1.15 d, as many columns as the count needs, settled
//           under 9.81 m/s2 for `warmup` steps with sleeping off (a
//           backfill under a moving wall never sleeps): every count has
//           the same depth, fall and contacts per particle, so the cost
//           per particle-step shows how the engine scales, not the scene;
//   column  the same lattice in a square block (as deep as wide), which
//           at 5000 and more particles is still collapsing when timed.
// Each scene is timed twice, paired: as it fell, then after World::compact
// (the same assembly made again in spatial order; what the wall and
// biaxial scenes do after their fall) and 30 steps to rebuild its contact
// impulses. Each time, in interleaved blocks, three modes are timed and
// their medians printed, with the contacts per particle (touching body
// pairs x 2 / particles) at the end:
//   bare       b2World::Step alone (the record is built only on demand);
//   record     the whole contact record read after every step;
//   wall_use   one body's record every step and the whole record every
//              200 steps (what the wall scene reads).
//
//   build/bench_dem [--scene bed|column] [--max-particles N] [--blocks B]
//                   [--block S] [--warmup W] [--shape disc|dodecagon|voronoi]
//                   [--count N]
//   build/bench_dem --full-wall
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rampart/dem/wall_scene.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/shapes.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart;

namespace {

// Shapes of about 1 m: discs, random dodecagons, or Voronoi cells of unit
// mean area (scaled from a Halton tessellation).
packing::ParticleList shapes(const std::string& kind, int count) {
  if (kind == "voronoi") {
    const double side = std::sqrt(static_cast<double>(count));
    const packing::Rect domain{0, 0, side, side};
    packing::SeedOptions so;
    so.count = count;
    packing::TessellationOptions t;
    t.min_edge = 0.003;  // Box2D welds closer vertices
    return packing::particles_from_cells(
        packing::tessellate(domain, packing::make_seeds(domain, so), t));
  }
  packing::ShapeOptions o;
  o.family = kind == "disc" ? packing::ShapeFamily::kDisc
                            : packing::ShapeFamily::kDodecagon;
  return packing::make_particles(count, o);
}

enum class Mode { kBare, kFullRecord, kOneBody };

struct Timings {
  double bare = 0, full = 0, one_body = 0;  // median ms per step
  int made = 0;
  double contacts_per_particle = 0;  // 2 x touching pairs / particles
  // Box2D's own profile of the bare steps, median ms per step: contact
  // update (narrow phase), solver set-up, velocity and position
  // iterations, broad phase; "islands": the rest of the solve (building
  // the islands, a depth-first walk over every contact edge); "outside":
  // the step's time outside Box2D's own (rampart's checks before and
  // after each step); and Box2D's fixture-pair contacts per particle.
  double collide = 0, solve_init = 0, solve_velocity = 0, solve_position = 0,
         broadphase = 0, islands = 0, outside = 0;
  double engine_contacts_per_particle = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The scene: `list` on the lattice, settled for `warmup` steps; `base` is
// its floor.
struct Scene {
  dem::World world;
  dem::BodyId base = dem::kNoBody;
  int made = 0;
};

Scene make_scene(const packing::ParticleList& list, bool bed, int warmup) {
  dem::WorldOptions wo;
  wo.gravity = 9.81;
  dem::World world(wo);
  world.set_sleeping_allowed(false);
  const int n = static_cast<int>(list.size());
  constexpr int kBedRows = 20;
  const int across =
      bed ? (n + kBedRows - 1) / kBedRows
          : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double pitch = 1.15;
  const double w = across * pitch;
  dem::BodyId base = world.add_static_edge({0, 0}, {w, 0}, 0.4663).id;
  world.add_static_edge({0, 0}, {0, 3 * w}, 0.4663);
  world.add_static_edge({w, 0}, {w, 3 * w}, 0.4663);
  int made = 0;
  for (int i = 0; i < n; ++i) {
    packing::Particle p = list[static_cast<std::size_t>(i)];
    p.position = {(i % across + 0.5) * pitch, (i / across + 0.5) * pitch};
    if (world.add_particle(p, 2660.0, 0.4663).ok()) ++made;
  }
  world.run(warmup);
  return {std::move(world), base, made};
}

// The scene's three modes timed in interleaved blocks of `block` steps
// (`blocks` rounds): the pile keeps evolving, and interleaving gives every
// mode the same mix of states.
Timings time_modes(Scene& scene, int blocks, int block) {
  dem::World& world = scene.world;
  const dem::BodyId base = scene.base;
  Timings t;
  t.made = scene.made;
  std::vector<double> ms[3];
  constexpr int kPhases = 7;
  std::vector<double> phase[kPhases];
  for (int r = 0; r < blocks; ++r) {
    for (Mode mode : {Mode::kBare, Mode::kFullRecord, Mode::kOneBody}) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int s = 0; s < block; ++s) {
        const auto s0 = std::chrono::steady_clock::now();
        world.step();
        if (mode == Mode::kBare) {
          const double ms_step =
              1e3 * std::chrono::duration<double>(
                        std::chrono::steady_clock::now() - s0)
                        .count();
          const dem::World::StepProfile p = world.last_step_profile();
          const double parts[kPhases] = {
              p.collide,
              p.solve_init,
              p.solve_velocity,
              p.solve_position,
              p.broadphase,
              p.solve - p.solve_init - p.solve_velocity - p.solve_position,
              ms_step - p.step};
          for (int i = 0; i < kPhases; ++i) phase[i].push_back(parts[i]);
        }
        if (mode == Mode::kFullRecord) world.contacts();
        // A wall scene: one body's contacts every step, the whole record
        // at the output rows (about every 200 steps by default).
        if (mode == Mode::kOneBody) {
          world.contact_force(base);
          if (world.step_count() % 200 == 0) world.contacts();
        }
      }
      ms[static_cast<int>(mode)].push_back(
          1e3 *
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
              .count() /
          block);
    }
  }
  int touching = 0;
  for (const auto& c : world.contacts().pairs())
    if (world.kind(c.a) == dem::BodyKind::kParticle &&
        world.kind(c.b) == dem::BodyKind::kParticle)
      ++touching;
  t.contacts_per_particle = 2.0 * touching / std::max(1, t.made);
  t.engine_contacts_per_particle =
      static_cast<double>(world.last_step_profile().engine_contacts) /
      std::max(1, t.made);
  t.collide = median(phase[0]);
  t.solve_init = median(phase[1]);
  t.solve_velocity = median(phase[2]);
  t.solve_position = median(phase[3]);
  t.broadphase = median(phase[4]);
  t.islands = median(phase[5]);
  t.outside = median(phase[6]);
  t.bare = median(ms[0]);
  t.full = median(ms[1]);
  t.one_body = median(ms[2]);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int max_particles = 10000, blocks = 9, block = 20, warmup = 300;
  bool bed = true;
  std::vector<std::string> kinds = {"disc", "dodecagon", "voronoi"};
  std::vector<int> counts = {500, 1000, 2000, 5000, 10000};
  // --full-wall: the full-size passive wall of Li (2020), ch. 7 (the scene's
  // defaults: dodecagons, condition B, H = 20 sizes, W = 4 H, travel to
  // d/H = 1), timed once; about half an hour.
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--full-wall")) {
      dem::WallScene scene(dem::WallSceneOptions{});
      const dem::WallResult r = scene.run();
      std::printf(
          "full-size passive wall: %d particles, %ld steps, %.0f s (%.2f "
          "ms/step), K_peak %.3f at d/H %.3f, K_critical %.3f, %s\n",
          r.summary.particles, r.summary.steps, r.summary.seconds,
          r.summary.ms_per_step, r.summary.K_peak, r.summary.d_over_h_at_peak,
          r.summary.K_critical, dem::termination_name(r.status.kind));
      return r.status.failed() ? 3 : 0;
    }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-particles"))
      max_particles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--blocks"))
      blocks = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--block"))
      block = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--warmup"))
      warmup = std::max(0, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--scene"))
      bed = std::strcmp(argv[i + 1], "column") != 0;
    else if (!std::strcmp(argv[i], "--shape"))
      kinds = {argv[i + 1]};
    else if (!std::strcmp(argv[i], "--count"))
      counts = {std::max(1, std::atoi(argv[i + 1]))};
  }
  std::printf("scene: %s, %d warm-up steps\n", bed ? "bed (20 rows)" : "column",
              warmup);
  std::printf(
      "%10s %10s %10s %10s %12s %12s %12s %10s %10s %14s %10s %10s   %s\n",
      "shape", "particles", "bodies", "world", "ms_bare", "ms_record",
      "ms_wall_use", "record", "wall_use", "us_per_p_step", "contacts",
      "b2contacts",
      "us per particle-step in: collide solve_init velocity position "
      "broadphase islands outside");
  for (const std::string& kind : kinds) {
    for (int n : counts) {
      if (n > max_particles) continue;
      Scene scene = make_scene(shapes(kind, n), bed, warmup);
      for (const char* world : {"as-fallen", "compacted"}) {
        if (world[0] == 'c') {
          scene.world.compact(4.0);
          scene.world.run(30);  // contacts made again, impulses rebuilt
        }
        const Timings t = time_modes(scene, blocks, block);
        std::printf(
            "%10s %10d %10d %10s %12.3f %12.3f %12.3f %9.1f%% %9.1f%% %14.3f "
            "%10.2f %10.2f   %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n",
            kind.c_str(), n, t.made, world, t.bare, t.full, t.one_body,
            100.0 * (t.full / t.bare - 1.0),
            100.0 * (t.one_body / t.bare - 1.0),
            1e3 * t.bare / std::max(1, t.made), t.contacts_per_particle,
            t.engine_contacts_per_particle, 1e3 * t.collide / t.made,
            1e3 * t.solve_init / t.made, 1e3 * t.solve_velocity / t.made,
            1e3 * t.solve_position / t.made, 1e3 * t.broadphase / t.made,
            1e3 * t.islands / t.made, 1e3 * t.outside / t.made);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
