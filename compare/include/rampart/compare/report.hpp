// report.html of a comparison: one self-contained page (inline SVG and
// CSS, no script, no network) readable on a laptop screen and in print.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rampart::compare {

// Sections: inputs, soil strength, K against d/H, the comparison table,
// the DLO mechanism, the design check, run facts. `k_svg` and
// `mechanism_svg` are SVG documents (an XML prologue is dropped);
// `resolved_case` is the TOML shown under inputs.
std::string report_html(const nlohmann::json& summary, const std::string& k_svg,
                        const std::string& mechanism_svg,
                        const std::string& resolved_case);

}  // namespace rampart::compare
