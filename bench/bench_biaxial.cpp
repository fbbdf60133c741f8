// Biaxial benchmark: wall-clock of the strength test on monosized discs
// at scaling ratio 40 (about 3500 discs deposited) sheared at 0.005 m/s to
// 15 % axial strain, and of one small-strain run (0.0005 m/s to 0.002 %
// deviatoric strain) on the same sample size. Prints a table; decides
// nothing. Deposition runs at the case default gravity (0.1 m/s2).
//
//   build/bench_biaxial [--width W] [--strain E] [--skip-strength]
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "rampart/dem/biaxial_scene.hpp"

using namespace rampart;

namespace {

void row(const char* name, const dem::BiaxialResult& r) {
  const dem::BiaxialSummary& s = r.summary;
  std::printf("%-14s %9d %9ld %9ld %9ld %10.1f %8.2f %8.2f %8.2f %10.3g %s\n",
              name, s.particles, s.steps, s.confinement_steps, s.shear_steps,
              s.seconds, s.ms_per_step, s.phi_peak_deg, s.phi_crit_deg, s.G0,
              dem::termination_name(r.status.kind));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  double width = 40, strain = 0.15;
  bool strength = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--width") && i + 1 < argc)
      width = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--strain") && i + 1 < argc)
      strain = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--skip-strength"))
      strength = false;
  }
  dem::BiaxialSceneOptions o;
  o.biaxial.width_particles = width;
  o.particles.shape = packing::ShapeFamily::kDisc;
  o.biaxial.axial_strain_limit = strain;
  o.output.interval = 0.001;
  std::printf("%-14s %9s %9s %9s %9s %10s %8s %8s %8s %10s %s\n", "run",
              "particles", "steps", "confine", "shear", "seconds", "ms/step",
              "phi_peak", "phi_crit", "G0_Pa", "end");
  dem::BiaxialSceneOptions small = o;
  small.biaxial.protocol = dem::BiaxialProtocol::kSmallStrain;
  small.biaxial.platen_friction = 1.0;  // small-strain study, Li (2020) ch. 6
  row("small-strain", dem::run_biaxial_scene(small));
  if (strength) row("strength", dem::run_biaxial_scene(o));
  return 0;
}
