// Parameter studies (`rampart sweep`): a study file names a base case and
// axes over any case key; each expanded case is identified by a hash of
// its resolved content.
//
// Study file (TOML; paths relative to the file):
//   [study]
//   base = "../wall.toml"        # the base case
//   combine = "product"          # product | zip (axes of equal length)
//   set = ["wall.travel_dH=0.2"]   # --set overrides applied to every case
//   [[axis]]                     # one per axis, in this order
//   key = "wall.friction"        # any case key, dotted as for --set
//   values = [0.0, 0.15, 0.3]    # or from/to/step, or from/to/count[/log]
//   [report]                     # the study report (optional)
//   x = "wall.friction"          # an axis key or a summary field (or a
//                                # list of them: one figure per x and y)
//   y = ["K_peak", "K_critical"] # summary fields, dotted when nested
//   group = "wall.condition"     # with a summary-field x: one series per
//                                # value of this axis
//   [slurm]                      # per-task resources of --emit-slurm
//   time = "04:00:00"
//   cpus_per_task = 1
//   mem = "4G"
//   partition = ""               # empty: the cluster's default
//   tasks = 0                    # job-array size; 0: one task per case
// A product runs the first axis slowest. The seed axis `scene.seed` is
// the replicate axis of the report: values differing only in it are
// averaged with a 95 % interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

// The most cases a study expands to (a product's or a zip's length, so
// also the most values of one axis): each case is resolved and hashed when
// the study is read, and the largest thesis studies have a few hundred.
inline constexpr std::size_t kMaxStudyCases = 10000;

struct StudyAxis {
  std::string key;
  std::vector<std::string> values;  // as --set values ("0.15", "A", "[1, 2]")
};

struct StudyReportSpec {
  std::vector<std::string> x;  // empty: no report figures
  std::vector<std::string> y;
  std::string group;
};

struct SlurmResources {
  std::string time = "04:00:00";
  int cpus_per_task = 1;
  std::string mem = "4G";
  std::string partition;
  int tasks = 0;  // 0: one per case
};

struct StudyCase {
  std::string hash;                 // case_content_hash of `resolved`
  std::vector<std::string> values;  // one per axis
  Case resolved;
  double expected_cost = 0;  // relative; larger runs first
};

struct Study {
  std::filesystem::path file;
  std::filesystem::path base;
  bool zip = false;
  std::vector<std::string> fixed;  // the [study] set overrides
  std::vector<StudyAxis> axes;
  StudyReportSpec report;
  SlurmResources slurm;
  std::vector<StudyCase> cases;  // expansion order
};

// Reads and expands a study file. Throws InputError naming the study
// field (or the case key, with the case's own rule) for anything invalid:
// a missing base, an unknown axis key, an empty axis, a bad range, an
// axis or a product of axes over kMaxStudyCases, zip axes of different
// lengths, a report key that is not an axis, a value
// breaking its field's rule, two axis points giving the same case.
Study load_study(const std::filesystem::path& file);

// 16 hex digits (FNV-1a, 64 bit) of the canonical JSON of the resolved
// case (keys sorted): equal cases hash equal however their files order
// keys, and any change of any field changes it.
std::string case_content_hash(const Case& c);

// "i/n" (0 <= i < n) -> {i, n}; InputError otherwise.
struct Shard {
  int index = 0, count = 1;
};
Shard parse_shard(const std::string& text);

// The case indices of shard i of n: every case in exactly one shard
// (k mod n == i), so shards are disjoint and cover the study.
std::vector<std::size_t> shard_cases(std::size_t cases, const Shard& shard);

// Relative cost of a case (for longest-first scheduling): particles times
// steps for the DEM scenes, nodes^1.5 for the DLO, cells for a packing.
double expected_cost(const Case& c);

}  // namespace rampart::compare
