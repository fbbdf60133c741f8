#include "rampart/compare/core/run_time_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rampart/compare/core/messages.hpp"

namespace rampart::compare {
namespace {

// Settling after the free fall, as a fraction of the free-fall steps: the
// median over the calibration runs of docs/benchmarks.md (0.24 to 0.75 on
// walls and strength tests of 230 to 1974 particles; a loose sample,
// deposited at a higher friction, took 1.2).
constexpr double kSettleFraction = 0.5;
// The same under the height rule (dem.deposition_rest = "height"), which
// ends when the pile's mean height stops moving: the two ratio-40
// strength tests it ended settled for 0.14 and 0.21 of their 4104-step
// free fall (4685 and 4985 steps; docs/benchmarks.md, "Biaxial test"), a
// quarter rounding them up.
constexpr double kHeightSettleFraction = 0.25;

// The deposition's drop column (dem/src/deposition.hpp): it starts this
// many particle sizes above the base and its bounding circles fill this
// fraction of its area.
constexpr double kDropClearanceSizes = 10.0;
constexpr double kDropFill = 0.4;

struct ShapeCost {
  std::string_view shape;
  double falling;   // µs per particle-step while depositing, at 1000
  double settled;   // µs per particle-step compacted and loaded, at 1000
  double exponent;  // the cost grows as particles^exponent
};

// The medians of cost / (particles / 1000)^exponent over the calibration
// runs' stages (bench/stage_costs.sh on this machine, 131 to 1974
// particles: docs/benchmarks.md, "Run-time model"); the exponents are near
// bench_dem's growth of a compacted bed (Box2D's island build and solver
// set-up, docs/benchmarks.md "DEM engine"), a little less in the scenes.
// clang-format off
constexpr ShapeCost kCosts[] = {
    {"disc",      0.94, 1.10, 0.10},
    {"dodecagon", 2.47, 2.55, 0.15},
    {"ngon",      2.47, 2.55, 0.15},
    {"hexagon",   1.38, 1.53, 0.15},
    {"voronoi",   1.17, 1.73, 0.15},
};
// clang-format on

}  // namespace

double RunTimeEstimate::seconds() const {
  double s = 0;
  for (const StageEstimate& e : stages) s += e.seconds();
  return s;
}

std::string RunTimeEstimate::text() const {
  const double total = seconds();
  const bool minutes = total >= 120;
  const double unit = minutes ? 60.0 : 1.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "about %.2g %s (", total / unit,
                minutes ? "min" : "s");
  std::string out = buf;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%s %.2g", i ? ", " : "",
                  stages[i].stage.c_str(), stages[i].seconds() / unit);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, " %s; %.0f particles)", minutes ? "min" : "s",
                stages.empty() ? 0.0 : stages.back().particles);
  return out + buf;
}

void print_predicted_time(const ScenePlan& plan, const std::string& scene) {
  if (quiet()) return;
  for (const PlanCost& c : plan.cost)
    if (c.name == "predicted_seconds")
      std::fprintf(stderr, "rampart: %s run time predicted %s\n", scene.c_str(),
                   c.how.c_str());
}

double us_per_particle_step(std::string_view shape, bool falling,
                            double particles) {
  const ShapeCost* cost = &kCosts[1];
  for (const ShapeCost& c : kCosts)
    if (c.shape == shape) cost = &c;
  const double at_1000 = falling ? cost->falling : cost->settled;
  return at_1000 * std::pow(std::max(particles, 1.0) / 1000.0, cost->exponent);
}

double deposition_steps(double particles, double d, double width,
                        double gravity, double dt, dem::DepositionRest rest) {
  const double bounding_area = particles * std::numbers::pi * d * d / 4.0;
  const double top =
      kDropClearanceSizes * d + bounding_area / (kDropFill * width);
  const double fall = std::sqrt(2.0 * top / gravity) / dt;
  const double settle = rest == dem::DepositionRest::kHeight
                            ? kHeightSettleFraction
                            : kSettleFraction;
  return std::ceil((1.0 + settle) * fall);
}

}  // namespace rampart::compare
