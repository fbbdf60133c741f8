// The tradeoff's results (tradeoff.hpp): each setting set against its
// knob's reference, written as tradeoff.csv, tradeoff.md and one Pareto
// figure per model. Private to compare/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rampart/compare/core/statistics.hpp"
#include "tradeoff/tradeoff_knobs.hpp"

namespace rampart::compare {

// What a setting's runs gave: per seed for the DEM (in seed order), one
// value for the DLO and the characteristics.
struct SettingOutcome {
  Setting setting;
  std::string status;    // done | failed | partial | not run | invalid
  double seconds = NAN;  // mean wall clock per run
  std::vector<double> K_peak, K_critical, K;
  double inertial_number = NAN;
  bool quasi_static = true;
};

struct TradeoffRow {
  std::string model, knob, setting, status, reference, note;
  bool base = false, is_reference = false;
  int runs = 0;
  double seconds = NAN, predicted_seconds = NAN;
  MeanInterval K_peak, K_critical;
  double K = NAN;
  // Relative deviation from the reference: DEM the mean and 95 % interval
  // of the per-seed ratios minus one, the others the plain ratio minus one.
  MeanInterval dev_K_peak, dev_K_critical;
  double dev_K = NAN;
  double inertial_number = NAN;
  std::string quasi_static;  // "true" | "false" | "" (not a DEM row)
};

// One row per outcome of a knob (given cheapest first): the reference is
// the last outcome with status "done".
std::vector<TradeoffRow> rows_against_reference(
    const std::vector<SettingOutcome>& knob);

// DIR/tradeoff.csv, DIR/tradeoff.md, DIR/pareto_<model>.{png,pdf,svg}.
void write_tradeoff_tables(const std::vector<TradeoffRow>& rows,
                           const std::filesystem::path& dir);

}  // namespace rampart::compare
