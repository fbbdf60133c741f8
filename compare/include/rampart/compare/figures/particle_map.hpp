// Particle maps of a DEM wall snapshot (Li 2020, ch. 7), drawn with cairo:
// every particle a disc of the mean size coloured by its accumulated
// rotation (blue clockwise, red anticlockwise, full colour at the 95th
// percentile of |rotation|), optional displacement arrows and normal
// force chains (line width proportional to the force), and optionally the
// DLO mechanism's slip lines over it at the same scale (the mechanism
// overlay) with the Rankine rupture line from the wall toe.
#pragma once

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace rampart::compare {

enum class ParticleColour {
  kRotation,       // accumulated rotation, diverging blue-white-red
  kContactNumber,  // distinct particle and boundary neighbours pressing
                   // on it, white (0) to dark green (>= 6)
};

struct ParticleMapOptions {
  double particle_size = 1.0;  // m, disc diameter drawn
  ParticleColour colour = ParticleColour::kRotation;
  bool arrows = true;         // total displacement since the wall started
  bool force_chains = false;  // particle-particle normal forces
  // DLO mechanism.json (lines with "a", "b", "shear", "normal"); null: none.
  nlohmann::json mechanism;
  // Rankine rupture line from (0, toe_y) at this angle from horizontal
  // (deg; 45 - phi/2 passive, 45 + phi/2 active); <= 0: none.
  double rankine_angle_deg = 0.0;
  double toe_y = 0.0;
  // The measured rupture line from the same toe (deg; <= 0: none).
  double measured_angle_deg = 0.0;
  // The DLO K the mechanism belongs to (NaN: not said).
  double mechanism_K = std::numeric_limits<double>::quiet_NaN();
  double phi_deg = 0.0;  // the strength of the mechanism and Rankine line
  std::string title;
};

// Angle from horizontal (deg) of the rupture surface of a passive wall
// snapshot, measured from the particles' displacements: in each column one
// particle size wide, the lowest particle that has moved by more than half
// the wall's displacement `wall_displacement` marks the base of the moving
// wedge; the line through the wall toe (0, toe_y) fitted to those points
// by least squares gives the angle. NaN when nothing moved.
double measured_rupture_angle_deg(const nlohmann::json& snapshot,
                                  double wall_displacement, double toe_y,
                                  double particle_size);

// Writes STEM.png, STEM.pdf, STEM.svg for one snapshot (an element of
// snapshots.json's "snapshots"). Returns the SVG text.
std::string write_particle_map(const nlohmann::json& snapshot,
                               const ParticleMapOptions& options,
                               const std::filesystem::path& stem);

}  // namespace rampart::compare
