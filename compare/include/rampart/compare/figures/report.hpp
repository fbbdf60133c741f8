// report.html of a comparison: one self-contained page (inline SVG and
// CSS, no script, no network) readable on a laptop screen and in print.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rampart::compare {

// The figures a report embeds, each an SVG document (an XML prologue is
// dropped).
struct ReportFigures {
  std::string biaxial_phi, biaxial_volume;  // empty: phi from the case
  std::string k_vs_dh;
  std::string k_vs_tan_delta;
  std::string delta_vs_delta_w;
  std::string mechanism;
  // Further particle maps, each with its caption.
  std::vector<std::pair<std::string, std::string>> maps;
};

// Sections: inputs, soil strength, K against d/H, K and wall friction, the
// comparison table, the DLO mechanism and particle maps, the design check,
// run facts. `resolved_case` is the TOML shown under inputs.
std::string report_html(const nlohmann::json& summary,
                        const ReportFigures& figures,
                        const std::string& resolved_case);

}  // namespace rampart::compare
