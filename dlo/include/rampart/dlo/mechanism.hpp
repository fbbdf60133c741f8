// The collapse mechanism of a DLO solution: the velocity field recovered
// from the line jumps, mechanism.json and an SVG drawing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rampart/dlo/dlo.hpp"

namespace rampart::dlo {

struct VelocitySample {
  Vec2 at;
  Vec2 velocity;
};

// A line's jump in world coordinates: the velocity above it minus below
// (lines run with a.x <= b.x), from its shear and opening jumps.
Vec2 jump_of(const DloLine& line);

// Soil velocity at `at`, found by walking up from the base (at rest) and
// adding the jump of every mechanism line crossed. Points exactly on a
// line take the value below it. Valid for domains whose lowest boundary
// is fixed (every builder here).
Vec2 velocity_at(const Problem& problem, const std::vector<DloLine>& lines,
                 Vec2 at);

// Samples on a regular grid of about `count` points inside the domain.
std::vector<VelocitySample> sample_velocities(const Problem& problem,
                                              const std::vector<DloLine>& lines,
                                              int count);

// mechanism.json: {"format": "rampart.mechanism", "version": 1, "domain":
// [[x, y], ...], "edges": ["free"|"fixed"|"symmetry"|"moving", ...],
// "block_velocity": [vx, vy], "lines": [{"a", "b", "shear", "normal",
// "edge"}], "velocity_samples": [{"at", "velocity"}]}
nlohmann::json mechanism_json(const Problem& problem, const DloResult& result,
                              int samples = 400);

// Domain outline (moving block blue, fixed boundaries black, free surface
// grey) and the mechanism lines in red, width proportional to the jump.
std::string mechanism_svg(const Problem& problem, const DloResult& result);

}  // namespace rampart::dlo
