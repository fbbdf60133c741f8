// The validation vocabulary every module speaks: a refused input is a
// structured value (which field, what value, which rule), built here and
// only here, so no caller ever has to take a message apart to learn which
// field was at fault.
//
// Convention: an options struct's `bool validate(Invalid* why = nullptr)
// const` returns false and fills *why with the first rule its fields break.
// A module names its fields as its own struct does ("dt", "phi"); the layer
// that fed it renames the field to the key the user wrote (Invalid::field is
// data, so that is a table lookup, not text surgery).
#pragma once

#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace rampart {

struct Invalid {
  std::string field;  // "dt", "wall.friction", "edge 3"
  std::string value;  // the refused value as text; empty when not one value
  std::string rule;   // "must be in [0, 1]"

  // "field = value: rule", or "field: rule" when there is no single value.
  std::string message() const {
    if (value.empty()) return field + ": " + rule;
    return field + " = " + value + ": " + rule;
  }
  bool operator==(const Invalid&) const = default;
};

inline std::ostream& operator<<(std::ostream& out, const Invalid& why) {
  return out << why.message();
}

// Text of a refused value: as an ostream writes it (6 significant digits),
// strings as given.
template <class T>
std::string invalid_value_text(const T& value) {
  if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    return std::string(std::string_view(value));
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

// Fills *why (when given) and returns false, so a validate() reads
//   if (!(dt > 0)) return refuse(why, "dt", dt, "must be > 0");
template <class T>
bool refuse(Invalid* why, std::string_view field, const T& value,
            std::string_view rule) {
  if (why) {
    why->field = std::string(field);
    why->value = invalid_value_text(value);
    why->rule = std::string(rule);
  }
  return false;
}

// A rule about a field as a whole (no single value to show).
inline bool refuse(Invalid* why, std::string_view field,
                   std::string_view rule) {
  if (why) *why = Invalid{std::string(field), {}, std::string(rule)};
  return false;
}

// The same failure with the field renamed (a nested struct's field under its
// parent's name, or a module field under the case key that fed it).
inline Invalid renamed(Invalid why, std::string field) {
  why.field = std::move(field);
  return why;
}

}  // namespace rampart
