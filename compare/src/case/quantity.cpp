#include "rampart/compare/case/quantity.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include "rampart/base/angles.hpp"
#include "rampart/base/text.hpp"

namespace rampart::compare {
namespace {

struct Unit {
  std::string_view name;
  std::string_view kind;  // "a length", "a stress", ...
  double factor;          // value in the kind's base unit per 1 of this
};

// Base units: m, Pa, N/m, deg, s, m/s, m/s2, kg/m3, N/m3. Radians go
// through rampart::deg (angles.hpp), as every conversion of the project.
constexpr std::array kUnits = {
    Unit{"m", "a length", 1.0},
    Unit{"mm", "a length", 1e-3},
    Unit{"cm", "a length", 1e-2},
    Unit{"km", "a length", 1e3},
    Unit{"Pa", "a stress", 1.0},
    Unit{"kPa", "a stress", 1e3},
    Unit{"MPa", "a stress", 1e6},
    Unit{"GPa", "a stress", 1e9},
    Unit{"N/m2", "a stress", 1.0},
    Unit{"kN/m2", "a stress", 1e3},
    Unit{"N/m", "a force per metre", 1.0},
    Unit{"kN/m", "a force per metre", 1e3},
    Unit{"MN/m", "a force per metre", 1e6},
    Unit{"deg", "an angle", 1.0},
    Unit{"rad", "an angle", 0.0},  // no factor: converted by rampart::deg
    Unit{"s", "a time", 1.0},
    Unit{"ms", "a time", 1e-3},
    Unit{"min", "a time", 60.0},
    Unit{"h", "a time", 3600.0},
    Unit{"m/s", "a speed", 1.0},
    Unit{"mm/s", "a speed", 1e-3},
    Unit{"cm/s", "a speed", 1e-2},
    Unit{"m/s2", "an acceleration", 1.0},
    Unit{"kg/m3", "a density", 1.0},
    Unit{"t/m3", "a density", 1e3},
    Unit{"g/cm3", "a density", 1e3},
    Unit{"N/m3", "a unit weight", 1.0},
    Unit{"kN/m3", "a unit weight", 1e3},
};

const Unit* find_unit(std::string_view name) {
  for (const Unit& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace

std::string_view field_unit(const FieldSpec& field) {
  const std::string_view unit = field.unit();
  return find_unit(unit) ? unit : std::string_view{};
}

std::optional<double> parse_quantity(std::string_view text,
                                     const FieldSpec& field, std::string* why) {
  const std::string key(field.key);
  const std::string_view own = field_unit(field);
  text = trim_blanks(text);
  double number = 0.0;
  const auto [end, ec] =
      std::from_chars(text.data(), text.data() + text.size(), number);
  if (ec != std::errc() || end == text.data()) {
    why->clear();  // not a quantity at all: the caller's type error
    return std::nullopt;
  }
  const std::string_view unit_text =
      trim_blanks(text.substr(static_cast<std::size_t>(end - text.data())));
  const Unit* unit = find_unit(unit_text);
  if (unit == nullptr) {
    // Appended, not concatenated: GCC 12 misreads "..." + std::string here
    // as an overlapping copy (a -Wrestrict false positive).
    std::string message = "\"";
    message.append(unit_text).append(
        "\" is not a unit rampart reads (m, mm, kPa, MPa, kN/m, deg, rad, s, "
        "m/s, kg/m3, kN/m3, ...)");
    *why = std::move(message);
    return std::nullopt;
  }
  if (own.empty()) {
    *why = key + " has no unit to convert " + std::string(unit_text) +
           " to: give the number alone";
    return std::nullopt;
  }
  const Unit* target = find_unit(own);
  if (target->kind != unit->kind) {
    *why = std::string(unit->name) + " is " + std::string(unit->kind) + "; " +
           key + " is kept in " + std::string(own) + ", " +
           std::string(target->kind);
    return std::nullopt;
  }
  if (!std::isfinite(number)) {
    *why = "expected a finite number";
    return std::nullopt;
  }
  const double base =
      unit->name == "rad" ? rampart::deg(number) : number * unit->factor;
  return base / target->factor;
}

}  // namespace rampart::compare
