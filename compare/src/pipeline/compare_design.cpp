#include "pipeline/compare_design.hpp"

#include <cmath>
#include <vector>

#include "pipeline/dem_seeds.hpp"
#include "rampart/compare/core/finite_summary.hpp"
#include "rampart/theory/design_check.hpp"

namespace rampart::compare {
namespace {

using nlohmann::json;

const char* kMethods[] = {"rankine", "coulomb", "powrie", "sokolovskii", "dlo"};

// The design DLO is NaN exactly when its solve failed (recorded in the
// comparison's dlo_failures).
const std::string kDesignDloFailed =
    "the DLO at the design strengths failed (dlo_failures)";

// One wall kind the check is made for.
struct DesignWall {
  std::string label;
  theory::DesignWallFriction friction;
  std::string delta_from;
};

std::vector<DesignWall> design_walls(const Case& c, const DesignInputs& in) {
  const std::string from = c.get_string("design.delta_from");
  if (from == "wall" || from == "mobilised") {
    DesignWall w;
    w.delta_from = from;
    w.friction.from_wall_type = false;
    w.friction.delta_k_deg =
        from == "wall" ? in.wall_delta : std::max(0.0, in.mobilised_delta);
    w.label = from == "wall" ? "the case's wall (delta_k = atan(wall.friction))"
                             : "the DEM's mobilised wall friction";
    return {w};
  }
  std::vector<DesignWall> walls;
  for (const auto& [label, k] : std::vector<std::pair<std::string, double>>{
           {"precast or sheet pile (k = 2/3)", 2.0 / 3.0},
           {"cast in situ (k = 1)", 1.0}}) {
    DesignWall w;
    w.label = label;
    w.delta_from = "wall-type";
    w.friction.k = k;
    walls.push_back(w);
  }
  return walls;
}

json combination_json(const theory::DesignKp& d,
                      const theory::DesignGeometry& g,
                      const theory::DesignAction& a, bool has_action) {
  const theory::Ec7Combination& f = d.factors;
  json j = {{"combination", f.name},  {"gamma_phi", f.gamma_phi},
            {"gamma_G", f.gamma_G},   {"gamma_Q", f.gamma_Q},
            {"gamma_Re", f.gamma_Re}, {"phi_d", d.phi_d},
            {"delta_d", d.delta_d}};
  json K = json::object(), P = json::object(), U = json::object();
  const double effect = theory::design_effect(a, f);
  for (const char* m : kMethods) {
    const double k = theory::design_k(d, m);
    const bool failed = std::isnan(k);
    const theory::PassiveForce force =
        theory::design_passive_force(k, g, f.gamma_Re);
    set_result(K, m, k, failed, kDesignDloFailed);
    set_result(P, m, force.force, failed, kDesignDloFailed);
    if (has_action)
      set_result(U, m, effect / force.force, failed, kDesignDloFailed);
  }
  j["K_p_d"] = K;
  j["P_d_kN_per_m"] = P;
  j["lever_arm_m"] = theory::design_passive_force(1.0, g, f.gamma_Re).lever_arm;
  if (has_action) {
    j["E_d_kN_per_m"] = effect;
    j["utilisation"] = U;
  }
  // The earlier flat fields, for readers of older summaries.
  for (const char* m : kMethods) j[m] = K[m];
  if (K["dlo"].is_null()) j["dlo_null_reason"] = kDesignDloFailed;
  return j;
}

json wall_json(const DesignWall& w, const Case& c, const DesignInputs& in,
               const theory::DesignGeometry& g, json assumed) {
  const theory::DesignAction a{c.get_double("design.action"),
                               c.get_double("design.action_variable")};
  const bool has_action = a.permanent > 0 || a.variable > 0;
  const auto rows = theory::design_passive_coefficients(
      in.phi_peak, in.phi_crit, w.friction, in.dlo_K);
  json combos = json::array();
  for (const theory::DesignKp& d : rows)
    combos.push_back(combination_json(d, g, a, has_action));
  const int gi =
      has_action ? theory::governing_by_utilisation(rows, "sokolovskii", g, a)
                 : theory::governing_combination(rows, "sokolovskii");
  const theory::DesignKp& gov = rows[gi];
  const double design_K =
      gov.sokolovskii / (gov.factors.gamma_G * gov.factors.gamma_Re);
  if (c.get_string("design.delta_from") == "assumed")
    assumed.insert(assumed.begin(), "delta");
  json j = {{"wall", w.label},
            {"delta_from", w.delta_from},
            {"height_m", g.height},
            {"unit_weight_kN_per_m3", g.unit_weight},
            {"surcharge_kPa", g.surcharge},
            {"assumed", assumed},
            {"combinations", combos},
            {"governing", gov.factors.name},
            {"governed_by",
             has_action ? "the largest utilisation E_d / R_d (sokolovskii)"
                        : "the smallest K_p,d / (gamma_G gamma_R;e) "
                          "(sokolovskii): no design action given"},
            {"design_K_per_unit_action", design_K},
            {"DEM_K_peak_over_design", in.k_peak.mean / design_K},
            {"DEM_K_critical_over_design", in.k_crit.mean / design_K}};
  if (w.friction.from_wall_type)
    j["k"] = w.friction.k;
  else
    j["delta_k"] = w.friction.delta_k_deg;
  if (has_action)
    j["action_kN_per_m"] = {{"permanent", a.permanent},
                            {"variable", a.variable}};
  set_result(j, "DEM_K_half_percent_over_design", in.k_half.mean / design_K,
             in.k_half.n == 0, kNoHalfPercent);
  set_result(j, "DLO_over_sokolovskii", gov.dlo / gov.sokolovskii,
             std::isnan(gov.dlo), kDesignDloFailed);
  return j;
}

}  // namespace

json design_check_json(const Case& c, const DesignInputs& in) {
  theory::DesignGeometry g;
  json assumed = json::array();
  g.height = c.get_double("design.height");
  if (g.height == 0.0) {
    g.height = in.dem_height;
    assumed.push_back("height");
  }
  g.unit_weight = c.get_double("design.unit_weight");
  if (g.unit_weight == 0.0) {
    g.unit_weight = 18.0;
    assumed.push_back("unit_weight");
  }
  g.surcharge = c.get_double("design.surcharge");
  json walls = json::array();
  for (const DesignWall& w : design_walls(c, in))
    walls.push_back(wall_json(w, c, in, g, assumed));
  return walls;
}

}  // namespace rampart::compare
