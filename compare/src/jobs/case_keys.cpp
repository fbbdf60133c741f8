#include "jobs/case_keys.hpp"

#include <limits>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {

std::optional<std::string> case_key_of(std::string_view field,
                                       std::span<const CaseKey> table) {
  for (const CaseKey& k : table)
    if (k.field == field) return std::string(k.key);
  if (find_field(field) != nullptr) return std::string(field);
  return std::nullopt;
}

void throw_refused(const Invalid& why, std::span<const CaseKey> table,
                   std::string_view where) {
  if (const auto key = case_key_of(why.field, table))
    throw InputError(renamed(why, *key), *key, where);
  throw Error(ExitCode::kFailure, "internal error: " + std::string(where) +
                                      why.message() + " (no case key sets it)");
}

int int_field(const Case& c, std::string_view key) {
  const std::int64_t v = c.get_int(key);
  if (v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    throw InputError(
        Invalid{std::string(key), std::to_string(v),
                "must fit in an int (at most 2147483647 in magnitude)"},
        std::string(key));
  return static_cast<int>(v);
}

}  // namespace rampart::compare
