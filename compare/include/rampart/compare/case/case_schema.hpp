// The case-file schema: one table row per field (dotted key, type, default,
// rule, doc with units) plus a short list of cross-field rules. The loader,
// the resolved-case writer, the docs and the tests all iterate this table,
// so a field added here is parsed, validated, defaulted and written with no
// other change. Keys and defaults are those of docs/user-guide.md; each
// bound is the one the engine fed by the field can take.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rampart/base/invalid.hpp"

namespace rampart::compare {

class Case;

// A switch that may instead name where it applies: false (off), true
// (wherever the run offers it, e.g. at every snapshot) or a list of
// numbers (at exactly these). The file writes `false`, `true` or
// `[0.01, 0.05]`; an empty list is false.
struct Selection {
  bool all = false;
  std::vector<double> at;  // empty when `all`

  bool any() const { return all || !at.empty(); }
  bool operator==(const Selection&) const = default;
};

// Order matches FieldValue's alternatives, so FieldValue::index() is the
// FieldType.
enum class FieldType { kBool, kInt, kDouble, kString, kDoubles, kSelection };

using FieldValue = std::variant<bool, std::int64_t, double, std::string,
                                std::vector<double>, Selection>;

// "a boolean", "an integer", "a number", "a string", "a list of numbers",
// "a boolean or a list of numbers".
std::string_view expected_text(FieldType type);

struct Bound {
  double value;
  bool closed;  // true: the bound itself is allowed
};

// A numeric range (ints, doubles, and each element of a list of doubles or
// of a Selection's list) or
// a set of string choices; an empty Rule accepts anything of the right type.
struct Rule {
  std::optional<Bound> lower;
  std::optional<Bound> upper;
  std::vector<std::string_view> choices;

  // "must be in [0, 1]", "must be > 0", "must be one of a | b"; empty for
  // an empty rule.
  std::string describe() const;
  bool admits(double value) const;
  bool admits(std::string_view value) const;
};

struct FieldSpec {
  std::string_view key;  // dotted: "packing.imc.bins"
  FieldValue default_value;
  Rule rule;
  std::string_view doc;  // one line, with units

  FieldType type() const {
    return static_cast<FieldType>(default_value.index());
  }
  // "packing.imc" for "packing.imc.bins".
  std::string_view table() const { return key.substr(0, key.rfind('.')); }
  // "bins" for "packing.imc.bins".
  std::string_view name() const { return key.substr(key.rfind('.') + 1); }
  // The doc reads "unit; description" ("m/s; wall speed", "-; ..." for a
  // pure number), a unit alone ("Pa") or a description alone: its two
  // parts, either empty when the doc has none.
  std::string_view unit() const;
  std::string_view description() const;
};

// Every field, in the order tables and keys are written out.
std::span<const FieldSpec> case_schema();

// nullptr if `key` is not a field.
const FieldSpec* find_field(std::string_view key);
// Position of `key` in case_schema(), if it is a field.
std::optional<std::size_t> field_index(std::string_view key);
// True if `key` names a table (or sub-table) of the schema, e.g. "packing"
// or "packing.imc".
bool is_schema_table(std::string_view key);

// nullopt if `value` satisfies the field's rule, else the failure, whose
// message() reads "wall.friction = 1.3: must be in [0, 1]" (field
// "output.snapshots[1]" for a list element). Non-finite doubles are always
// rejected. `value` must hold the field's type.
std::optional<Invalid> check_field(const FieldSpec& field,
                                   const FieldValue& value);

// A constraint across fields. `key` is the field the message blames.
struct CrossFieldRule {
  std::string_view key;
  std::string_view rule;  // completes "<key> = <value>: <rule>"
  std::function<bool(const Case&)> holds;
};

std::span<const CrossFieldRule> cross_field_rules();

// The value as a TOML literal: true, 12, 0.5, 1.0, "text", [0.005, 0.02]
// (a Selection: true, false or its list). Doubles always carry a '.' or
// exponent so they read back as floats.
std::string to_toml_literal(const FieldValue& value);

// The unit a written value of this field is given in (a CSV column, a
// summary field): the schema's, "-" for a number without one, "" for text
// and flags.
std::string output_unit_of(const FieldSpec& field);

// The unit of a summary's embedded case ("case.wall.velocity" -> "m/s"),
// the schema's, for with_units (core/units.hpp); nullopt for any other
// path.
std::optional<std::string> case_path_unit(std::string_view path);

}  // namespace rampart::compare
