#include "rampart/packing/imc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include "dynamic_delaunay.hpp"
#include "rampart/packing/descriptors.hpp"
#include "random.hpp"

namespace rampart::packing {

bool ImcOptions::validate(const Rect& domain, int count, Invalid* why) const {
  if (!(sd > 0.0) || !std::isfinite(sd))
    return refuse(why, "sd", sd, "must be > 0");
  if (!(mean >= 0.0) || !std::isfinite(mean))
    return refuse(why, "mean", mean, "must be >= 0");
  if (bins < 2) return refuse(why, "bins", bins, "must be at least 2");
  if (max_attempts < 0)
    return refuse(why, "max_attempts", max_attempts, "must be >= 0");
  if (tries_per_seed < 1)
    return refuse(why, "tries_per_seed", tries_per_seed, "must be >= 1");
  if (!(tolerance >= 0.0))
    return refuse(why, "tolerance", tolerance, "must be >= 0");
  if (descriptor == ImcDescriptor::kArea && count > 0) {
    const double tiled = domain.area() / count;
    if (std::abs(mean - tiled) > 0.02 * tiled)
      return refuse(why, "mean", mean,
                    "an area target must be within 2 % of domain area / "
                    "count = " +
                        invalid_value_text(tiled) +
                        " m2 (the cells tile the domain)");
  } else if (descriptor == ImcDescriptor::kCircularity &&
             !(mean > 0.0 && mean <= 1.0)) {
    return refuse(why, "mean", mean, "a circularity target must be in (0, 1]");
  }
  return true;
}

int imc_attempt_cap(const ImcOptions& o, int seeds) {
  if (o.max_attempts > 0) return o.max_attempts;
  const long cap = static_cast<long>(kImcAttemptsPerSeed) * std::max(seeds, 1);
  return static_cast<int>(std::min<long>(cap, 2147483647L));
}

int imc_bin(const ImcOptions& o, double value) {
  const double lo = o.mean - 4.0 * o.sd;
  const double width = 8.0 * o.sd / o.bins;
  const double k = std::floor((value - lo) / width);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(o.bins - 1)));
}

std::vector<double> imc_target(const ImcOptions& o) {
  auto cdf = [&](double x) {
    return 0.5 * std::erfc(-(x - o.mean) / (o.sd * std::sqrt(2.0)));
  };
  std::vector<double> h(static_cast<std::size_t>(o.bins));
  const double lo = o.mean - 4.0 * o.sd;
  const double width = 8.0 * o.sd / o.bins;
  for (int i = 0; i < o.bins; ++i) {
    const double a = i == 0 ? 0.0 : cdf(lo + i * width);
    const double b = i == o.bins - 1 ? 1.0 : cdf(lo + (i + 1) * width);
    h[i] = b - a;
  }
  return h;
}

namespace {

double error_of(const std::vector<int>& counts,
                const std::vector<double>& target, int n) {
  double s = 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double d = static_cast<double>(counts[i]) / n - target[i];
    s += d * d;
  }
  return std::sqrt(s);
}

double descriptor_of(ImcDescriptor d, const ConvexPolygon& cell) {
  return d == ImcDescriptor::kArea ? cell.area() : circularity(cell);
}

// Cells grouped by bin, with O(1) removal, so a seed can be drawn from the
// most over-filled bin.
class BinMembers {
 public:
  BinMembers(int bins, int cells)
      : members_(bins), slot_(cells, -1), bin_(cells, -1) {}
  void put(int cell, int bin) {
    if (bin_[cell] == bin) return;
    if (bin_[cell] >= 0) {
      auto& m = members_[bin_[cell]];
      const int last = m.back();
      m[slot_[cell]] = last;
      slot_[last] = slot_[cell];
      m.pop_back();
    }
    bin_[cell] = bin;
    slot_[cell] = static_cast<int>(members_[bin].size());
    members_[bin].push_back(cell);
  }
  const std::vector<int>& in(int bin) const { return members_[bin]; }
  int size(int bin) const { return static_cast<int>(members_[bin].size()); }

 private:
  std::vector<std::vector<int>> members_;
  std::vector<int> slot_;
  std::vector<int> bin_;
};

Vec2 random_point_in(const std::array<Vec2, 3>& t, Random& rng) {
  double u = rng.uniform(), v = rng.uniform();
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  return t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]);
}

}  // namespace

double imc_error(const ImcOptions& o, const std::vector<double>& values) {
  std::vector<int> counts(static_cast<std::size_t>(o.bins), 0);
  for (double v : values) ++counts[imc_bin(o, v)];
  return error_of(counts, imc_target(o), static_cast<int>(values.size()));
}

ImcResult run_imc(const Rect& domain, const std::vector<Vec2>& seeds,
                  const ImcOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Random rng(o.seed);
  const int n = static_cast<int>(seeds.size());
  const Rect inner{
      domain.x0 + 1e-7 * domain.width(), domain.y0 + 1e-7 * domain.height(),
      domain.x1 - 1e-7 * domain.width(), domain.y1 - 1e-7 * domain.height()};
  DynamicDelaunay dt(seeds);
  const std::vector<double> target = imc_target(o);

  std::vector<int> scratch;
  std::vector<double> value(static_cast<std::size_t>(n));
  std::vector<int> bin(static_cast<std::size_t>(n));
  std::vector<int> counts(static_cast<std::size_t>(o.bins), 0);
  BinMembers members(o.bins, n);
  for (int i = 0; i < n; ++i) {
    value[i] =
        descriptor_of(o.descriptor, voronoi_cell(dt, i, domain, &scratch));
    bin[i] = imc_bin(o, value[i]);
    ++counts[bin[i]];
    members.put(i, bin[i]);
  }

  ImcResult r;
  double error = error_of(counts, target, n);
  r.error_initial = error;
  // A seed that gave up stays skipped until its own cell changes.
  std::vector<char> gave_up(static_cast<std::size_t>(n), 0);
  const int stall_limit = o.stall_limit > 0 ? o.stall_limit : n;
  const int attempt_cap = imc_attempt_cap(o, n);
  int stalled = 0;
  std::vector<int> order(static_cast<std::size_t>(o.bins));
  std::vector<int> old_ring, new_ring, affected;
  std::vector<double> new_value;
  std::vector<std::array<Vec2, 3>> triangles;

  while (true) {
    if (error <= o.tolerance) {
      r.stop_reason = "tolerance";
      break;
    }
    if (r.attempts >= attempt_cap) {
      r.stop_reason = "max_attempts";
      break;
    }
    if (stalled >= stall_limit) {
      r.stop_reason = "stalled";
      break;
    }

    // Rank bins by over-filling; draw a seed that has not given up.
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const double ea = double(counts[a]) / n - target[a];
      const double eb = double(counts[b]) / n - target[b];
      return ea != eb ? ea > eb : a < b;
    });
    int chosen = -1;
    for (int b : order) {
      if (double(counts[b]) / n <= target[b]) break;
      for (int pick = 0; pick < 32 && members.size(b) > 0; ++pick) {
        const int c = members.in(b)[rng.below(members.size(b))];
        if (!gave_up[c]) {
          chosen = c;
          break;
        }
      }
      if (chosen >= 0) break;
    }
    // Every over-filled bin is exhausted: any seed that has not given up
    // may still help by reshaping its neighbours' cells.
    for (int pick = 0; chosen < 0 && pick < 64; ++pick) {
      const int c = static_cast<int>(rng.below(n));
      if (!gave_up[c]) chosen = c;
    }
    if (chosen < 0) {
      r.stop_reason = "stalled";
      break;
    }
    ++r.iterations;

    bool moved = false;
    for (int t = 0; t < o.tries_per_seed && r.attempts < attempt_cap; ++t) {
      ++r.attempts;
      dt.triangles_around(chosen, &triangles);
      if (triangles.empty()) break;
      // A random point of the first ring, pulled towards the seed by a
      // random fraction: small moves are tried as often as large ones.
      const Vec2 here = dt.position(chosen);
      const Vec2 far =
          random_point_in(triangles[rng.below(triangles.size())], rng);
      const Vec2 p = here + rng.uniform() * (far - here);
      if (!inner.contains(p)) continue;
      const Vec2 old_pos = here;
      dt.neighbours(chosen, &old_ring);
      if (!dt.move(chosen, p)) continue;
      dt.neighbours(chosen, &new_ring);
      // Only the moved seed and its old and new neighbours change cells.
      affected.assign(old_ring.begin(), old_ring.end());
      affected.insert(affected.end(), new_ring.begin(), new_ring.end());
      affected.push_back(chosen);
      std::sort(affected.begin(), affected.end());
      affected.erase(std::unique(affected.begin(), affected.end()),
                     affected.end());
      new_value.resize(affected.size());
      for (std::size_t k = 0; k < affected.size(); ++k) {
        const int c = affected[k];
        new_value[k] =
            descriptor_of(o.descriptor, voronoi_cell(dt, c, domain, &scratch));
        --counts[bin[c]];
        ++counts[imc_bin(o, new_value[k])];
      }
      const double trial = error_of(counts, target, n);
      if (trial < error) {
        error = trial;
        for (std::size_t k = 0; k < affected.size(); ++k) {
          const int c = affected[k];
          value[c] = new_value[k];
          bin[c] = imc_bin(o, value[c]);
          members.put(c, bin[c]);
          gave_up[c] = 0;
        }
        ++r.accepted;
        moved = true;
        break;
      }
      for (std::size_t k = 0; k < affected.size(); ++k) {
        const int c = affected[k];
        ++counts[bin[c]];
        --counts[imc_bin(o, new_value[k])];
      }
      dt.move(chosen, old_pos);
    }
    if (moved) {
      stalled = 0;
    } else {
      gave_up[chosen] = 1;
      ++stalled;
    }
    r.steps.push_back({r.iterations, r.attempts, r.accepted, error});
  }

  r.seeds.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r.seeds[i] = dt.position(i);
  r.error_final = error;
  r.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  return r;
}

}  // namespace rampart::packing
