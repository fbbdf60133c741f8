// Inverse Monte-Carlo targeting of a cell-descriptor distribution
// (Li 2020, ch. 4).
//
// Stages: triangulate the seeds -> histogram of the descriptor against the
// target -> repeat { pick a seed from the most over-filled bin -> try
// positions inside its first ring -> re-tessellate the moved seed and its
// old and new neighbours only -> keep the move if eq 4.1 drops } -> stop.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/geometry.hpp"

namespace rampart::packing {

enum class ImcDescriptor { kArea, kCircularity };

inline constexpr int kImcAttemptsPerSeed = 1000;

struct ImcOptions {
  ImcDescriptor descriptor = ImcDescriptor::kArea;
  double mean = 1.0;  // target mean (m2 for area)
  double sd = 0.1;    // target standard deviation, > 0
  int bins = 20;      // histogram bins over mean +- 4 sd
  // Total trial moves; 0: until the fit stalls or reaches `tolerance`,
  // with at most kImcAttemptsPerSeed per seed (on 400 to 3200 seeds the
  // stall came after 28 to 52 per seed).
  int max_attempts = 0;
  int tries_per_seed = 10;  // trial positions before giving up on a seed
  double tolerance = 0.0;   // stop once E <= tolerance
  // Stop after this many seeds in a row gave up (0: the seed count).
  int stall_limit = 0;
  std::uint64_t seed = 1;

  // Also checks the target against the tiling: an area target's mean must
  // be within 2 % of domain area / count, since the cells tile the domain.
  bool validate(const Rect& domain, int count, Invalid* why = nullptr) const;
};

// Histogram of `values` and the target's bin probabilities; both sum to 1.
struct ImcHistogram {
  std::vector<double> observed;
  std::vector<double> target;
};

struct ImcStep {
  int iteration = 0;  // seeds tried so far
  int attempts = 0;   // trial moves so far
  int accepted = 0;   // accepted moves so far
  double error = 0.0;
};

struct ImcResult {
  std::vector<Vec2> seeds;
  double error_initial = 0.0;
  double error_final = 0.0;
  int iterations = 0;
  int attempts = 0;
  int accepted = 0;
  double seconds = 0.0;
  std::string stop_reason;     // "tolerance" | "max_attempts" | "stalled"
  std::vector<ImcStep> steps;  // one per iteration
};

// A run's part of summary.json: error_initial, error_final, iterations,
// attempts, accepted, stop_reason, seconds. The seeds are the packing's,
// the steps imc.csv.
void to_json(nlohmann::json& j, const ImcResult& r);

// The trial moves a run may make on `seeds` seeds: max_attempts, or for 0
// kImcAttemptsPerSeed x seeds.
int imc_attempt_cap(const ImcOptions& options, int seeds);

// Bin index of a value (values beyond the range fall in the end bins).
int imc_bin(const ImcOptions& options, double value);
// Target probability of each bin (normal distribution, tails folded into
// the end bins).
std::vector<double> imc_target(const ImcOptions& options);
// Eq 4.1: E = sqrt(sum_i (h_i - H_i)^2) over the histogram of `values`.
double imc_error(const ImcOptions& options, const std::vector<double>& values);

// Moves the seeds (which must be distinct and inside the domain) towards
// the target. Deterministic for a given options.seed.
ImcResult run_imc(const Rect& domain, const std::vector<Vec2>& seeds,
                  const ImcOptions& options);

}  // namespace rampart::packing
