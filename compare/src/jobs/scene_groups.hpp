// Private: the case fields the DEM scenes share (particles, packing.skin,
// dem), and the progress line both scenes print on stderr.
#pragma once

#include <chrono>
#include <string>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/dem/scene_options.hpp"

namespace rampart::compare {

// Fills the shared groups from the case; throws InputError naming the key
// for a shape the scenes cannot generate. "voronoi" leaves the generated
// shape at its default: the cells come from voronoi_backfill.hpp.
void read_scene_groups(const Case& c, dem::SceneParticles* particles,
                       dem::ScenePacking* packing, dem::SceneDem* dem);

// What names one run among others running beside it (a comparison's
// seeds and wall frictions): "wall (seed 2, tan dw 0.30)", "biaxial (seed
// 1)". Progress and the predicted time carry it.
std::string run_label(const Case& c, const std::string& scene);

// Progress on stderr (docs/user-guide.md): a bar redrawn in place on a
// terminal while it is the only progress line of the process, else a
// plain line every 10 % of the run (so runs side by side never draw over
// each other). `detail` is the scene's own part ("d/H 0.0123  K 2.31").
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  // Restarts the clock (the motion's first row, not deposition).
  void start();
  void operator()(double fraction, long steps, const std::string& detail);

 private:
  std::string label_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  double next_ = 0.1;
};

}  // namespace rampart::compare
