// Field maps of a DEM wall snapshot (Li 2020, ch. 7), drawn with cairo like
// the particle maps:
//  - local void ratio on the snapshot's grid of cells (exact particle-cell
//    intersection areas, computed by the DEM when it took the snapshot);
//  - local volumetric strain per time step from the Delaunay triangulation
//    of the particle centroids and their velocities: a circle at each
//    triangle's centroid, its area proportional to |strain|, red for
//    dilation and blue for contraction.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/packing/geometry.hpp"

namespace rampart::compare {

// One Delaunay triangle of particle centroids. The velocity is taken as
// linear over it, so its gradient is constant and its trace, the rate of
// area change per unit area, is the volumetric strain rate (1/s, dilation
// positive).
struct StrainTriangle {
  std::array<int, 3> particles;  // indices into the snapshot's particles
  packing::Vec2 centroid;
  double area = 0.0;
  double volumetric_rate = 0.0;
};

// The triangles of a snapshot's centroids; triangles with an edge longer
// than `max_edge` (m) are left out: across the free surface and the
// corners the hull's triangles join particles that do not touch.
std::vector<StrainTriangle> volumetric_strain_rates(
    const nlohmann::json& snapshot, double max_edge);

struct FieldMapOptions {
  double particle_size = 1.0;     // m
  double time_step = 1.0 / 60.0;  // s; strain per step = rate x time_step
  std::string title;  // empty: a description of the map and its scale
};

// STEM.png, STEM.pdf, STEM.svg; the SVG text is returned. The void-ratio
// colours run from the grid's smallest e (light) to its 95th percentile
// (dark); cells above the surface are left blank.
std::string write_void_ratio_map(const nlohmann::json& snapshot,
                                 const FieldMapOptions& options,
                                 const std::filesystem::path& stem);
// Circle radius reaches 0.6 particle sizes at the 95th percentile of
// |strain| (larger ones are capped there).
std::string write_volumetric_strain_map(const nlohmann::json& snapshot,
                                        const FieldMapOptions& options,
                                        const std::filesystem::path& stem);

}  // namespace rampart::compare
