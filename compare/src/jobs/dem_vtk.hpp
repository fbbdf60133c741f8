// Private: the ParaView files of a DEM run (docs/user-guide.md, "ParaView
// files"). Each frame the scene hands over becomes three files in
// DIR/vtk/ (particles_NNN.vtp, contacts_NNN.vtp, boundaries_NNN.vtp, NNN
// the frame's number), and the collections that index them by d/H or
// axial strain are rewritten after each: <scene>.pvd with the three as
// parts of one dataset, and particles.pvd, contacts.pvd and
// boundaries.pvd for each alone (ParaView colours each by its own array).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/vtk.hpp"
#include "rampart/dem/frame.hpp"

namespace rampart::compare {

// The frames output.vtk asks for: every output.snapshots value for true,
// its own list, none for false.
std::vector<double> vtk_frame_targets(const Case& c);

// A frame's three datasets.
vtk::PolyData particles_polydata(const dem::AssemblyFrame& frame,
                                 const std::string& measure);
vtk::PolyData contacts_polydata(const dem::AssemblyFrame& frame,
                                const std::string& measure);
vtk::PolyData boundaries_polydata(const dem::AssemblyFrame& frame,
                                  const std::string& measure);

class DemVtkSeries {
 public:
  // `scene` names the run's collection ("wall"); `measure` the frames'
  // clock, a field data array of every file and the collections'
  // timestep ("d_over_H", "axial_strain").
  DemVtkSeries(std::filesystem::path dir, std::string scene,
               std::string measure);

  // Writes the frame's files, then the collections. A frame of the same
  // step as the last (two targets passed in one row) only adds its target
  // to the last one's.
  void write(const dem::AssemblyFrame& frame);
  // Writes the collections of the frames so far (none: empty ones).
  void finish() const;

  // summary.json's "vtk": the collection, the per-kind collections, what
  // their timestep is, and each frame's targets, d/H or strain, time, step
  // and files (paths relative to DIR).
  nlohmann::json summary() const;

 private:
  struct Written {
    std::vector<double> targets;
    double reached = 0, time = 0;
    long step = 0;
    std::vector<std::string> files;
  };

  std::filesystem::path dir_;
  std::string scene_, measure_;
  std::vector<Written> frames_;
};

}  // namespace rampart::compare
