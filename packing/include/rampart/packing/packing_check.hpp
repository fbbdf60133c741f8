// The rules a packing read from a file must keep before any model uses it:
// every index within what it indexes, every coordinate finite and inside
// the domain, every cell convex and counter-clockwise, the cells apart, and
// every contact lying on the two edges it names. A packing this library
// builds keeps them by construction; a file may not.
#pragma once

#include "rampart/base/invalid.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::packing {

// False with *why naming the element as packing.json does
// ("cells[4].vertices[2]", "contacts[7].edge_a") and the rule it breaks.
//
// Overlaps: cells are swept by bounding box and each pair whose boxes meet
// is clipped against each other; an intersection above 1e-9 of the smaller
// cell's area is an overlap (shared edges clip to zero area). The sweep
// costs about n log n plus the pairs of touching boxes (a few per cell in
// a tessellation).
bool check_packing(const Packing& packing, Invalid* why = nullptr);

}  // namespace rampart::packing
