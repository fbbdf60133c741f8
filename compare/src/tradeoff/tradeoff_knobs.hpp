// The knobs `rampart bench tradeoff` turns (tradeoff.hpp): each setting a
// set of case overrides on a model's base case. Private to compare/.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

struct Setting {
  std::string model;       // "dem" | "dlo" | "characteristics"
  std::string knob;        // e.g. "dem.dt"
  std::string value;       // its label, e.g. "1/30 s"
  Case resolved;           // the model's base case with the setting's overrides
  bool valid = true;       // false: the overrides break a rule, or n/a
  bool base = false;       // the resolved case is the base case itself
  std::string note;        // why invalid, not run, ...
  double predicted = NAN;  // s per run, from the cost model
  // The characteristics run in process: their outcome is kept here.
  std::string status;
  double measured_seconds = NAN;
  double K = NAN;
};

// A knob's settings run from the cheapest (coarsest) to the most
// expensive; the last that finishes is the knob's reference.
struct Knob {
  std::string model, name;
  std::vector<Setting> settings;
};

// The case's DEM wall as the tradeoff runs it: scene.kind = "wall", no
// snapshots (the tradeoff reads K alone, so it pays for K alone).
Case base_wall_case(const Case& c);

// `c` once per seed, `seeds` of them: scene.seed, scene.seed + 1, ...
std::vector<Case> seed_cases(const Case& c, int seeds);

std::vector<Knob> dem_knobs(const Case& wall);
std::vector<Knob> dlo_knobs(const Case& dlo);
// (surface points, fan lines) of the characteristics nets, coarse to fine.
std::vector<std::pair<int, int>> characteristics_nets();

}  // namespace rampart::compare
