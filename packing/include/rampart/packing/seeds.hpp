// Seed points for Voronoi tessellations (Li 2020, ch. 4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/geometry.hpp"

namespace rampart::packing {

enum class SeedKind { kUniform, kHalton, kGrid, kRotatedGrid };

// Parses "uniform" | "halton" | "grid" | "rotated-grid"; false if unknown.
bool parse_seed_kind(const std::string& name, SeedKind* kind);
const char* seed_kind_name(SeedKind kind);

// The most seeds (cells) a packing may ask for (SeedOptions::validate).
inline constexpr int kMaxSeedCount = 1000000;

struct SeedOptions {
  SeedKind kind = SeedKind::kHalton;
  int count =
      400;  // requested seeds, [1, kMaxSeedCount]; grids: the nearest lattice
  std::uint64_t seed = 1;   // random stream; every choice derives from it
  double angle_deg = 60.0;  // rotated grid: lattice rotation, deg
  double jitter = 1.0;  // grids: fraction of a block a seed may wander, [0, 1]

  bool validate(Invalid* why = nullptr) const;
};

// Seeds inside `domain`. Uniform and Halton give exactly `count` points.
// A grid uses nx x ny square-ish blocks with nx * ny closest to `count`;
// a rotated grid keeps the lattice points (of block area = domain area /
// count) that fall inside the domain, so its count is near `count`.
std::vector<Vec2> make_seeds(const Rect& domain, const SeedOptions& options);

// Radical inverse of i in the given base (the Halton coordinate).
double radical_inverse(std::uint64_t i, unsigned base);

}  // namespace rampart::packing
