// The collapse mechanism of a rigid-block solution: mechanism.json and an
// SVG drawing (blocks coloured by rotation, velocity arrows).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rampart/dlo/blocks.hpp"

namespace rampart::dlo {

// {"format": "rampart.block-mechanism", "version": 1, "lambda",
//  "driven_velocity": [vx, vy],
//  "blocks": [{"id", "centroid": [x, y], "velocity": [vx, vy], "spin"}],
//  "interfaces": [{"a", "b", "p": [x, y], "q": [x, y], "normal_force",
//                  "shear_force", "opening", "sliding"}]}
// b is -1 for the ground and -2 for the driven body. Velocities are those
// of the mechanism normalised so the load does unit work.
nlohmann::json block_mechanism_json(const BlockProblem& problem,
                                    const BlockResult& result);

// Blocks filled by spin (blue clockwise, white none, red anticlockwise,
// full colour at the 95th percentile of |spin|), an arrow per moving block
// from its centroid (twice the mean block size at the 95th percentile
// speed, capped at twice that), supports black, the driven body's
// interfaces blue. y points up.
std::string block_mechanism_svg(const BlockProblem& problem,
                                const BlockResult& result);

}  // namespace rampart::dlo
