#include "tradeoff/tradeoff_knobs.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>

#include "rampart/compare/case/inertial_rates.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/compare/study/study.hpp"

namespace rampart::compare {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

Setting make_setting(const Case& base, const std::string& model,
                     const std::string& knob, const std::string& value,
                     const std::vector<std::string>& sets) {
  Setting s;
  s.model = model;
  s.knob = knob;
  s.value = value;
  s.resolved = base;
  try {
    apply_overrides(s.resolved, sets);
    s.resolved.validate();
  } catch (const InputError& e) {
    s.valid = false;
    s.note = e.what();
    return s;
  }
  s.base = case_content_hash(s.resolved) == case_content_hash(base);
  return s;
}

// `values` with the case's own value in place of the one within 1e-4
// (relative) of it (a case's dt = 0.0166667 is the list's 1/60), or
// added; ascending, or descending when larger values cost less.
std::vector<double> with_own(std::vector<double> values, double own,
                             bool descending) {
  bool found = false;
  for (double& v : values)
    if (std::abs(v - own) <= 1e-4 * std::abs(own)) {
      v = own;
      found = true;
    }
  if (!found) values.push_back(own);
  std::sort(values.begin(), values.end());
  if (descending) std::reverse(values.begin(), values.end());
  return values;
}

std::string dt_label(double dt) {
  const double per = 1.0 / dt;
  if (std::abs(per - std::round(per)) < 1e-3 * per)
    return "1/" + std::to_string(static_cast<long>(std::round(per))) + " s";
  return short_number(dt) + " s";
}

std::string inertial_label(const Case& wall, double I) {
  return "I = " + short_number(I) +
         " (v = " + short_number(wall_velocity_for_inertial_number(wall, I)) +
         " m/s)";
}

// The --set lines of a wall speed at inertial number I; a case that gives
// its speed as an inertial number gets the new one too, so that its record
// stays consistent.
std::vector<std::string> wall_speed_sets(const Case& wall, double I) {
  std::vector<std::string> sets = {
      "wall.velocity=" + number(wall_velocity_for_inertial_number(wall, I))};
  if (wall.get_double("wall.inertial_number") > 0)
    sets.push_back("wall.inertial_number=" + number(I));
  return sets;
}

std::vector<std::string> with(std::vector<std::string> sets,
                              std::string first) {
  sets.insert(sets.begin(), std::move(first));
  return sets;
}

double inertial_number_of(const Case& wall) {
  return wall.get_double("wall.velocity") /
         wall_velocity_for_inertial_number(wall, 1.0);
}

Knob numeric_knob(const Case& base, const std::string& model,
                  const std::string& key, const std::vector<double>& values,
                  bool descending,
                  const std::function<std::string(double)>& label,
                  bool integer = false) {
  Knob k{model, key, {}};
  const double own =
      integer ? static_cast<double>(base.get_int(key)) : base.get_double(key);
  for (double v : with_own(values, own, descending)) {
    const std::string text =
        integer ? std::to_string(static_cast<long>(std::lround(v))) : number(v);
    k.settings.push_back(
        make_setting(base, model, key, label(v), {key + "=" + text}));
  }
  return k;
}

}  // namespace

std::vector<Case> seed_cases(const Case& c, int seeds) {
  std::vector<Case> out;
  const std::int64_t seed0 = c.get_int("scene.seed");
  for (int k = 0; k < seeds; ++k) {
    Case s = c;
    s.set("scene.seed", seed0 + k);
    out.push_back(s);
  }
  return out;
}

Case base_wall_case(const Case& c) {
  Case w = c;
  w.set("scene.kind", std::string("wall"));
  w.set("output.snapshots", std::vector<double>{});
  w.validate();
  return w;
}

std::vector<Knob> dem_knobs(const Case& wall) {
  std::vector<Knob> knobs;
  const std::string m = "dem";
  knobs.push_back(numeric_knob(
      wall, m, "dem.dt",
      {1.0 / 15, 1.0 / 30, 1.0 / 60, 1.0 / 120, 1.0 / 240, 1.0 / 480}, true,
      dt_label));
  auto plain = [](double v) { return short_number(v); };
  knobs.push_back(numeric_knob(wall, m, "dem.velocity_iterations",
                               {2, 4, 8, 16, 32}, false, plain, true));
  knobs.push_back(numeric_knob(wall, m, "dem.position_iterations",
                               {1, 2, 3, 6, 12}, false, plain, true));
  {
    Knob k{m, "wall speed (inertial number)", {}};
    for (double I : with_own({4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4},
                             inertial_number_of(wall), true))
      k.settings.push_back(make_setting(
          wall, m, k.name, inertial_label(wall, I), wall_speed_sets(wall, I)));
    knobs.push_back(std::move(k));
  }
  knobs.push_back(numeric_knob(
      wall, m, "wall.height_particles", {10, 20, 40}, false,
      [](double v) { return "H/d = " + short_number(v); }, true));
  if (wall.get_string("particles.shape") == "voronoi" &&
      wall.get_string("packing.method") == "in_situ") {
    knobs.push_back(
        numeric_knob(wall, m, "packing.skin", {0.05, 0.01, 1e-3, 1e-4, 1e-5},
                     true, [](double v) { return short_number(v) + " m"; }));
  } else {
    Knob k{m, "packing.skin", {}};
    Setting s;
    s.model = m;
    s.knob = k.name;
    s.value = "-";
    s.valid = false;
    s.note =
        "not applicable: the skin is the gap between in-situ Voronoi "
        "cells; this backfill is deposited " +
        wall.get_string("particles.shape") + " particles";
    k.settings.push_back(s);
    knobs.push_back(std::move(k));
  }
  knobs.push_back(
      numeric_knob(wall, m, "output.interval", {0.005, 0.002, 0.001, 0.0005},
                   true, [](double v) { return short_number(v) + " d/H"; }));
  {
    Knob k{m, "wall.stop", {}};
    for (const char* v : {"settled", "travel"})
      k.settings.push_back(
          make_setting(wall, m, k.name, v, {std::string("wall.stop=") + v}));
    knobs.push_back(std::move(k));
  }
  // The pairs that matter most: the step against the solver's iterations
  // and against the wall's speed (3 x 3 around the case's own values).
  const double dt = wall.get_double("dem.dt");
  const std::vector<double> dts = {1.0 / 30, dt, 1.0 / 120};
  {
    Knob k{m, "dem.dt x dem.velocity_iterations", {}};
    const double vi =
        static_cast<double>(wall.get_int("dem.velocity_iterations"));
    for (double t : dts)
      for (double it : {4.0, vi, 16.0}) {
        const std::string its = std::to_string(std::lround(it));
        k.settings.push_back(make_setting(
            wall, m, k.name, dt_label(t) + ", " + its,
            {"dem.dt=" + number(t), "dem.velocity_iterations=" + its}));
      }
    knobs.push_back(std::move(k));
  }
  {
    Knob k{m, "dem.dt x wall speed", {}};
    for (double t : dts)
      for (double I : {2e-3, inertial_number_of(wall), 5e-4})
        k.settings.push_back(make_setting(
            wall, m, k.name, dt_label(t) + ", I = " + short_number(I),
            with(wall_speed_sets(wall, I), "dem.dt=" + number(t))));
    knobs.push_back(std::move(k));
  }
  return knobs;
}

std::vector<Knob> dlo_knobs(const Case& dlo) {
  std::vector<Knob> knobs;
  const std::string m = "dlo";
  const long nodes = static_cast<long>(dlo.get_int("dlo.nodes"));
  knobs.push_back(numeric_knob(
      dlo, m, "dlo.nodes", {250, 500, 1000, 2000, 4000, 8000}, false,
      [](double v) { return std::to_string(std::lround(v)); }, true));
  // Adaptive member adding against the full LP (every node pair) at
  // three sizes; the full LP is not tried above 1000 nodes (at 1000 it
  // takes 0.7 GB and 28 times the adaptive solve).
  std::vector<long> sizes = {250, 500};
  if (nodes <= 1000 &&
      std::find(sizes.begin(), sizes.end(), nodes) == sizes.end())
    sizes.push_back(nodes);
  for (long n : sizes) {
    Knob k{m, "dlo.adaptive (" + std::to_string(n) + " nodes)", {}};
    for (const char* v : {"true", "false"})
      k.settings.push_back(make_setting(
          dlo, m, k.name, std::string(v) == "true" ? "adaptive" : "full LP",
          {"dlo.nodes=" + std::to_string(n),
           std::string("dlo.adaptive=") + v}));
    knobs.push_back(std::move(k));
  }
  {
    // Every back end solves the same LP: the case's own is the reference.
    Knob k{m, "dlo.solver", {}};
    const std::string own = dlo.get_string("dlo.solver");
    std::vector<std::string> order;
    for (const char* v : {"glpk", "ipopt", "ipm"})
      if (v != own) order.push_back(v);
    order.push_back(own);
    for (const std::string& v : order)
      k.settings.push_back(
          make_setting(dlo, m, k.name, v, {"dlo.solver=" + v}));
    knobs.push_back(std::move(k));
  }
  knobs.push_back(numeric_knob(dlo, m, "dlo.tolerance", {1e-4, 1e-6, 1e-8},
                               true, [](double v) { return short_number(v); }));
  {
    // The same nodes over the wedge's reach only, against the case's box.
    Knob k{m, "dlo.width_from", {}};
    for (const char* v : {"mechanism", "ratio"})
      k.settings.push_back(make_setting(dlo, m, k.name, v,
                                        {std::string("dlo.width_from=") + v}));
    knobs.push_back(std::move(k));
  }
  return knobs;
}

std::vector<std::pair<int, int>> characteristics_nets() {
  return {{12, 6},    {25, 12},   {50, 25},   {100, 50},
          {200, 100}, {400, 200}, {800, 400}, {1600, 800}};
}

}  // namespace rampart::compare
