// The biaxial test's curves, as an engineer reads a triaxial or biaxial
// test: the mobilised friction angle and the volumetric strain against the
// axial strain, with phi_peak and phi_crit marked and whether the
// critical-state detector certified the end of the test.
#pragma once

#include <filesystem>
#include <optional>

#include "rampart/compare/figures/plot.hpp"

namespace rampart::compare {

struct BiaxialCurvePlots {
  Plot phi, volume;
};

// From a biaxial run's series.csv (axial_strain, phi_mob,
// volumetric_strain, in the units it writes) and its phi_peak, phi_crit
// (deg) and axial strain at peak; nullopt when the file is missing or
// lacks the columns. `critical_state`: whether the detector certified it
// (the phi_crit level says "not certified" otherwise).
std::optional<BiaxialCurvePlots> biaxial_curve_plots(
    const std::filesystem::path& series, double phi_peak_deg,
    double phi_crit_deg, double axial_strain_at_peak, bool critical_state);

// Writes DIR/phi_vs_axial_strain.{png,pdf,svg} and
// DIR/volumetric_vs_axial_strain.{png,pdf,svg}.
void write_biaxial_curve_plots(const BiaxialCurvePlots& plots,
                               const std::filesystem::path& dir);

}  // namespace rampart::compare
