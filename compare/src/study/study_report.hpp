// The study report of a sweep: the mean and 95 % interval of each report
// field over the seed axis for every combination of the other axes
// (study_means.csv and a table), and each field drawn against the report's
// x. Private to compare/.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/compare/figures/plot.hpp"
#include "rampart/compare/study/study.hpp"

namespace rampart::compare {

using Fields = std::vector<std::map<std::string, std::string>>;

// A figure beside the report's own: its file stem and chart.
struct NamedPlot {
  std::string stem;
  Plot plot;
};

// `fields[k]`: case k's scalar summary fields by dotted name (empty for a
// case that did not finish). Writes study_means.csv, study_<field>.{png,
// pdf,svg}, the `extra` figures and study_report.html into `out`; returns
// the figure files.
nlohmann::json write_study_report(const Study& study, const Fields& fields,
                                  const std::string& status_line,
                                  const std::vector<NamedPlot>& extra,
                                  const std::filesystem::path& out);

// G0 of a biaxial study's small-strain runs against their initial void
// ratio and coordination number, one series per confining pressure, with
// the eq 6.12 and eq 6.11 curves of `fits` (fits.json's "all") at each
// pressure where the fit converged. Empty when no run has a G0.
std::vector<NamedPlot> small_strain_fit_plots(const Study& study,
                                              const Fields& fields,
                                              const nlohmann::json& fits);

}  // namespace rampart::compare
