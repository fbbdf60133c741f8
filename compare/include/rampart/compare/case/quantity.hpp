// Values given with a unit in case files and --set: "10 kPa", "2 m",
// "30 deg", "0.5 rad", "20 kN/m3". The number is converted to the unit the
// field is kept in (its schema unit, FieldSpec::unit: "Pa", "m", "deg",
// ...); a unit of another kind, or a field without one, is refused naming
// the field.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rampart/compare/case/case_schema.hpp"

namespace rampart::compare {

// The unit a field is kept in ("Pa", "m/s", "deg", "kN/m3"), or empty
// when it has none this module converts ("-", counts, d/H).
std::string_view field_unit(const FieldSpec& field);

// "<number> <unit>" (space optional) in the field's unit; nullopt with
// `why` ("kPa is a stress; biaxial.platen_velocity is kept in m/s") when
// the text is a number with a unit of another kind or none this module
// reads, and with `why` empty when it does not start with a number (the
// caller's type error then says what was expected).
std::optional<double> parse_quantity(std::string_view text,
                                     const FieldSpec& field, std::string* why);

}  // namespace rampart::compare
