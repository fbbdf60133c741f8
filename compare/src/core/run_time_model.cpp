#include "rampart/compare/core/run_time_model.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace rampart::compare {
namespace {

// Settling after the free fall, as a fraction of the free-fall steps: the
// median over the calibration runs of docs/benchmarks.md (0.24 to 0.75 on
// walls and strength tests of 230 to 1974 particles; a loose sample,
// deposited at a higher friction, took 1.2).
constexpr double kSettleFraction = 0.5;

// The deposition's drop column (dem/src/deposition.hpp): it starts this
// many particle sizes above the base and its bounding circles fill this
// fraction of its area.
constexpr double kDropClearanceSizes = 10.0;
constexpr double kDropFill = 0.4;

struct ShapeCost {
  std::string_view shape;
  double falling;  // µs per particle-step while depositing
  double settled;  // µs per particle-step once compacted and loaded
};

// Medians over the calibration runs (bench/stage_costs.sh on this machine:
// docs/benchmarks.md, "Run-time model").
constexpr ShapeCost kCosts[] = {
    {"disc", 0.97, 1.06},  {"dodecagon", 3.0, 2.3}, {"ngon", 3.0, 2.3},
    {"hexagon", 1.2, 1.4}, {"voronoi", 1.1, 1.5},
};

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
  for (const PlanCost& c : plan.cost)
    if (c.name == "predicted_seconds")
      std::fprintf(stderr, "rampart: %s run time predicted %s\n", scene.c_str(),
                   c.how.c_str());
}

double us_per_particle_step(std::string_view shape, bool falling) {
  for (const ShapeCost& c : kCosts)
    if (c.shape == shape) return falling ? c.falling : c.settled;
  return falling ? kCosts[1].falling : kCosts[1].settled;
}

double deposition_steps(double particles, double d, double width,
                        double gravity, double dt) {
  const double bounding_area = particles * std::numbers::pi * d * d / 4.0;
  const double top =
      kDropClearanceSizes * d + bounding_area / (kDropFill * width);
  const double fall = std::sqrt(2.0 * top / gravity) / dt;
  return std::ceil((1.0 + kSettleFraction) * fall);
}

}  // namespace rampart::compare
