// A summary's numbers are results; one that came out NaN or infinite
// (nlohmann::json would write it as null) is a failed solve, not an
// answer. A number a run may legitimately not have (a d/H the wall never
// reached, a model that failed and was recorded) is written as an explicit
// null with its reason beside it, "<key>_null_reason"; nulls are left
// alone by the check.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {

// Throws Error(kSolveFailed) naming the first non-finite number of
// `summary` by its path ("K", "mechanism.lambda", "rows[3]").
inline void require_finite_summary(const nlohmann::json& summary,
                                   const std::string& path = {}) {
  if (summary.is_number_float()) {
    if (!std::isfinite(summary.get<double>()))
      throw Error(ExitCode::kSolveFailed,
                  "the solve went non-finite: " + path + " = " +
                      (std::isnan(summary.get<double>()) ? "nan" : "inf") +
                      " in the summary");
  } else if (summary.is_object()) {
    for (const auto& [key, value] : summary.items())
      require_finite_summary(value, path.empty() ? key : path + "." + key);
  } else if (summary.is_array()) {
    for (std::size_t i = 0; i < summary.size(); ++i)
      require_finite_summary(summary[i], path + "[" + std::to_string(i) + "]");
  }
}

// obj[key] = value; but when `absent` (the value does not exist by
// design), null and obj[key + "_null_reason"] = reason. A value that is
// not absent is written as it is, so a NaN there fails the check above.
inline void set_result(nlohmann::json& obj, const std::string& key,
                       double value, bool absent, const std::string& reason) {
  if (!absent) {
    obj[key] = value;
    return;
  }
  obj[key] = nullptr;
  obj[key + "_null_reason"] = reason;
}

}  // namespace rampart::compare
