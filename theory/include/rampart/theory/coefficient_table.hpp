// Every earth pressure coefficient of a vertical wall retaining a
// horizontal cohesionless backfill for one soil friction angle phi and one
// wall friction angle delta, passive and active: Rankine, Coulomb,
// Powrie/Lancellotta and Sokolovskii's characteristics with the change
// its K shows when the net is doubled (the convergence check of
// characteristics_convergence). Each K is the normal component, as in
// earth_pressure.hpp. This is what `rampart theory` prints.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/theory/characteristics.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::theory {

struct CoefficientTableOptions {
  double phi = 30.0;           // deg, soil friction angle, in (0, 90)
  double delta = 0.0;          // deg, wall friction angle, in [0, phi]
  CharacteristicsOptions net;  // the Sokolovskii net (its refinement check
                               // runs at twice both counts)

  // Fields "phi", "delta", "surface_points", "fan_lines".
  bool validate(Invalid* why = nullptr) const;
};

// How the computation ended; the table's values mean something only when
// ok().
struct CoefficientTableStatus {
  enum class Kind { kOk, kInvalidInput, kCharacteristicsFailed };
  Kind kind = Kind::kOk;
  Invalid invalid;      // kInvalidInput: the first rule the options break
  std::string message;  // kCharacteristicsFailed: the net's own message

  bool ok() const { return kind == Kind::kOk; }
};

struct CoefficientTable {
  CoefficientTableStatus status;
  CoefficientTableOptions options;  // as asked
  EarthPressure rankine, coulomb, powrie;
  EarthPressure sokolovskii;  // at options.net
  // |K(2 x net) - K(net)| / K(2 x net); 0 when the doubled net failed.
  double Kp_change_on_refinement = 0.0;
  double Ka_change_on_refinement = 0.0;
};

CoefficientTable coefficient_table(const CoefficientTableOptions& options);

// The table as `rampart theory --json` prints it: {"phi", "delta",
// "component": "normal", "rankine", "coulomb", "powrie": {"Kp", "Ka"},
// "sokolovskii": {"Kp", "Ka", "surface_points", "fan_lines",
// "Kp_change_on_refinement", "Ka_change_on_refinement"}}.
nlohmann::json coefficient_table_json(const CoefficientTable& table);

}  // namespace rampart::theory
