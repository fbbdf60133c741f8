// packing.json (schema "rampart.packing", version 1) and an SVG picture.
//
// {
//   "format": "rampart.packing", "version": 1,
//   "domain": {"x0": .., "y0": .., "x1": .., "y1": ..},    // m
//   "chamfer": F, "skin": t,                                 // as applied
//   "cells": [{"id": i, "seed": [x, y], "vertices": [[x, y], ...]}],
//   "contacts": [{"a": i, "b": j, "edge_a": k, "edge_b": l,
//                 "segment": [[x, y], [x, y]]}],
//   "particles": [{"id": i, "shape": "polygon" | "disc",
//                  "position": [x, y], "angle": rad,
//                  "vertices": [[x, y], ...] | "radius": r}]
// }
// A tessellation has cells and contacts (vertices in world coordinates,
// CCW); a free particle list has particles (vertices in the particle's
// frame). Numbers are written at round-trip precision.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::packing {

inline constexpr int kPackingFormatVersion = 1;

nlohmann::json packing_to_json(const Packing& packing);
nlohmann::json particles_to_json(const Rect& domain,
                                 const ParticleList& particles);

// A document refused: which field ("cells[4].vertices[2]",
// "contacts[7].edge_a"), its value and the rule, as the validation
// vocabulary says; what() is "packing.json: " + why().message().
class PackingFormatError : public std::runtime_error {
 public:
  explicit PackingFormatError(Invalid why);
  const Invalid& why() const { return why_; }

 private:
  Invalid why_;
};

// Reads the cells and contacts back and checks them (check_packing, so a
// packing read is as safe to use as one built here). Throws
// PackingFormatError for a malformed document, an unknown version or a
// packing that breaks a rule.
Packing packing_from_json(const nlohmann::json& document);
ParticleList particles_from_json(const nlohmann::json& document);

// Cells filled, contacts drawn as lines, the domain outlined; y points up.
std::string packing_svg(const Packing& packing, double pixels_per_metre = 0.0);

}  // namespace rampart::packing
