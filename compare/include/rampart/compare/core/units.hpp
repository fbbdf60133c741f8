// The unit of every number rampart writes: summary.json carries a "units"
// object (the unit of each numeric field, by its JSON path) and every CSV
// header cell of a number carries its unit in brackets ("P [N/m]",
// "K [-]"). One table of output names here is the source of both.
//
// Units: SI, forces and energies per metre of depth (2D): N/m, J/m; "-" a
// pure number (K, d/H, strains, friction coefficients, ratios); "count" a
// number of things (particles, steps, runs); an output whose name ends in
// _kPa, _kN_per_m, _m, _deg is in that unit.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rampart::compare {

// The unit of an output named `name` (a summary field, a CSV column, the
// last part of a dotted name), "" for text and flags; nullopt when the
// name is not one rampart writes.
std::optional<std::string> output_unit(std::string_view name);

// A unit for names the table does not know (case keys: the schema's), or
// nullopt. Given the whole dotted path.
using UnitLookup = std::function<std::optional<std::string>(std::string_view)>;

// {"path": "unit"} for every numeric leaf of `summary` ("dem.K_peak.mean",
// "comparison[].K"): the leaf's own unit, or, for a statistic or a label
// (mean, sd, min, max, ci95_*, a method, a design approach), its nearest
// named parent's. A leaf no table knows is "?" (a test keeps there none).
nlohmann::json summary_units(const nlohmann::json& summary,
                             const UnitLookup& extra = nullptr);

// `summary` with its "units" object (replaced if there is one).
nlohmann::json with_units(nlohmann::json summary,
                          const UnitLookup& extra = nullptr);

// A CSV header: each name with " [unit]" where it is a number ("" units:
// text, flags, as they are); a name without a unit throws
// std::logic_error (every column rampart writes has one).
std::vector<std::string> csv_header(const std::vector<std::string>& names,
                                    const UnitLookup& extra = nullptr);

// A header cell without its unit: "P [N/m]" -> "P".
std::string_view csv_column_name(std::string_view cell);

}  // namespace rampart::compare
