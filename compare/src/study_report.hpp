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

#include "rampart/compare/study.hpp"

namespace rampart::compare {

// `fields[k]`: case k's scalar summary fields by dotted name (empty for a
// case that did not finish). Writes study_means.csv, study_<field>.{png,
// pdf,svg} and study_report.html into `out`; returns the figure files.
nlohmann::json write_study_report(
    const Study& study,
    const std::vector<std::map<std::string, std::string>>& fields,
    const std::string& status_line, const std::filesystem::path& out);

}  // namespace rampart::compare
