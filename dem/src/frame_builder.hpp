// Private: an AssemblyFrame (frame.hpp) from a scene's World, for both DEM
// scenes; each scene says which bodies are its boundaries and what the
// test's start was.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rampart/dem/frame.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dem {

struct FrameBody {
  BodyId body = kNoBody;
  int code = 0;  // < 0, the code contacts with the body carry
  std::string name;
};

struct FrameSource {
  const packing::ParticleList* particles = nullptr;  // shapes by index
  const std::vector<int>* index_of_id = nullptr;     // packing id -> index
  // Per index in `particles`, at the start of the test (empty before it:
  // no displacement or rotation yet).
  const std::vector<Vec2>* start_position = nullptr;
  const std::vector<double>* start_angle = nullptr;
  std::vector<FrameBody> boundaries;  // the bodies drawn as boundaries
  // The code a contact carries for a body: its particle id or its
  // boundary's code.
  std::function<int(BodyId)> code;
};

AssemblyFrame build_frame(const World& world, const FrameSource& source);

// The packing id -> index table of a particle list (-1 for ids it lacks).
std::vector<int> index_by_id(const packing::ParticleList& particles);

}  // namespace rampart::dem
