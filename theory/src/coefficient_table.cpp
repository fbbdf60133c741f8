#include "rampart/theory/coefficient_table.hpp"

namespace rampart::theory {

bool CoefficientTableOptions::validate(Invalid* why) const {
  return valid_friction_angles(phi, delta, why) && net.validate(why);
}

CoefficientTable coefficient_table(const CoefficientTableOptions& o) {
  CoefficientTable t;
  t.options = o;
  if (!o.validate(&t.status.invalid)) {
    t.status.kind = CoefficientTableStatus::Kind::kInvalidInput;
    return t;
  }
  t.rankine = rankine(o.phi);
  t.coulomb = coulomb(o.phi, o.delta);
  t.powrie = powrie(o.phi, o.delta);
  const CharacteristicsConvergence kp =
      characteristics_convergence(o.phi, o.delta, true, o.net);
  const CharacteristicsConvergence ka =
      characteristics_convergence(o.phi, o.delta, false, o.net);
  if (!kp.coarse.ok || !ka.coarse.ok) {
    t.status.kind = CoefficientTableStatus::Kind::kCharacteristicsFailed;
    t.status.message = kp.coarse.ok ? ka.coarse.message : kp.coarse.message;
    return t;
  }
  t.sokolovskii = {kp.coarse.K, ka.coarse.K};
  t.Kp_change_on_refinement = kp.relative_change;
  t.Ka_change_on_refinement = ka.relative_change;
  return t;
}

nlohmann::json coefficient_table_json(const CoefficientTable& t) {
  auto pair = [](const EarthPressure& k) {
    return nlohmann::json{{"Kp", k.Kp}, {"Ka", k.Ka}};
  };
  nlohmann::json sokolovskii = pair(t.sokolovskii);
  sokolovskii["surface_points"] = t.options.net.surface_points;
  sokolovskii["fan_lines"] = t.options.net.fan_lines;
  sokolovskii["Kp_change_on_refinement"] = t.Kp_change_on_refinement;
  sokolovskii["Ka_change_on_refinement"] = t.Ka_change_on_refinement;
  return {{"phi", t.options.phi},       {"delta", t.options.delta},
          {"component", "normal"},      {"rankine", pair(t.rankine)},
          {"coulomb", pair(t.coulomb)}, {"powrie", pair(t.powrie)},
          {"sokolovskii", sokolovskii}};
}

}  // namespace rampart::theory
