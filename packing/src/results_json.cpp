// The JSON of the packing's results: what summary.json holds of them (the
// case layer adds the case, the version and its own keys).
#include <nlohmann/json.hpp>

#include "rampart/packing/descriptors.hpp"
#include "rampart/packing/imc.hpp"
#include "rampart/packing/voronoi.hpp"

namespace rampart::packing {

void to_json(nlohmann::json& j, const Grading& g) {
  j = {{"D10", g.d10},
       {"D30", g.d30},
       {"D60", g.d60},
       {"U", g.uniformity},
       {"Z", g.curvature}};
}

void to_json(nlohmann::json& j, const PackingStatistics& s) {
  j = {{"cells", s.cells},
       {"contacts", s.contacts},
       {"domain_area", s.domain_area},
       {"cell_area_sum", s.cell_area_sum},
       {"void_ratio", s.void_ratio},
       {"mean_area", s.mean_area},
       {"area_cv", s.area_cv},
       {"mean_circularity", s.mean_circularity},
       {"grading", s.grading}};
}

void to_json(nlohmann::json& j, const ImcResult& r) {
  j = {{"error_initial", r.error_initial},
       {"error_final", r.error_final},
       {"iterations", r.iterations},
       {"attempts", r.attempts},
       {"accepted", r.accepted},
       {"stop_reason", r.stop_reason},
       {"seconds", r.seconds}};
}

void to_json(nlohmann::json& j, const TessellationReport& r) {
  j = {{"merged", r.merged_seeds}, {"moved_off_boundary", r.moved_seeds}};
}

}  // namespace rampart::packing
