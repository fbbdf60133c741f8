#include "jobs/scene_groups.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "jobs/case_keys.hpp"
#include "rampart/compare/core/messages.hpp"

namespace rampart::compare {

void read_scene_groups(const Case& c, dem::SceneParticles* p,
                       dem::ScenePacking* packing, dem::SceneDem* dem) {
  const std::string& shape = c.get_string("particles.shape");
  if (shape != "voronoi" && !packing::parse_shape_family(shape, &p->shape))
    throw InputError("particles.shape = \"" + shape + "\": unknown shape",
                     "particles.shape");
  p->size = c.get_double("particles.size");
  p->size_max = c.get_double("particles.size_max");
  p->aspect_ratio = c.get_double("particles.aspect_ratio");
  p->vertices = int_field(c, "particles.vertices");
  p->density = c.get_double("particles.density");
  p->friction = c.get_double("particles.friction");
  packing->skin = c.get_double("packing.skin");
  dem->dt = c.get_double("dem.dt");
  dem->velocity_iterations = int_field(c, "dem.velocity_iterations");
  dem->position_iterations = int_field(c, "dem.position_iterations");
  dem->setup_dt = c.get_double("dem.setup_dt");
  dem->setup_velocity_iterations =
      int_field(c, "dem.setup_velocity_iterations");
  dem->setup_position_iterations =
      int_field(c, "dem.setup_position_iterations");
  dem::parse_deposition_rest(c.get_string("dem.deposition_rest"),
                             &dem->deposition_rest);
  dem->gravity = c.get_double("dem.gravity");
  dem->deposition_friction = c.get_double("dem.deposition_friction");
  dem->compact = c.get_bool("dem.compact");
}

namespace {

// Progress lines alive in this process (a comparison runs its seeds on
// threads side by side).
std::atomic<int> g_progress_lines{0};

}  // namespace

std::string run_label(const Case& c, const std::string& scene) {
  char buf[96];
  if (scene == "wall")
    std::snprintf(buf, sizeof buf, "wall (seed %lld, tan dw %.2f)",
                  static_cast<long long>(c.get_int("scene.seed")),
                  c.get_double("wall.friction"));
  else
    std::snprintf(buf, sizeof buf, "%s (seed %lld)", scene.c_str(),
                  static_cast<long long>(c.get_int("scene.seed")));
  return buf;
}

ProgressLine::ProgressLine(std::string label)
    : label_(std::move(label)),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()) {
  ++g_progress_lines;
}

ProgressLine::~ProgressLine() { --g_progress_lines; }

void ProgressLine::start() { start_ = std::chrono::steady_clock::now(); }

void ProgressLine::operator()(double fraction, long steps,
                              const std::string& detail) {
  // A fraction past 1, infinite or NaN (a travel too short to divide by)
  // counts as done: the 10 % step below must always get past it.
  if (quiet()) return;
  fraction = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 1.0;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  const double ms_per_step =
      steps > 0 ? 1e3 * elapsed / static_cast<double>(steps) : 0.0;
  const double left =
      fraction > 0 ? std::max(0.0, elapsed * (1 - fraction) / fraction) : 0.0;
  if (terminal_ && g_progress_lines.load() == 1) {
    const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 30);
    std::fprintf(stderr, "\r[%-30s] %s  %.2f ms/step  %.0f s left ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 detail.c_str(), ms_per_step, left);
    if (fraction >= 1.0) std::fprintf(stderr, "\n");
  } else if (fraction >= next_) {
    std::fprintf(
        stderr, "rampart: %s %3.0f %%  %s  %.2f ms/step  %.0f s left\n",
        label_.c_str(), 100 * fraction, detail.c_str(), ms_per_step, left);
    next_ = 0.1 * (std::floor(fraction * 10 + 1e-9) + 1);
  }
}

}  // namespace rampart::compare
