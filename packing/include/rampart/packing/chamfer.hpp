// Chamfer ("cutting-edge") voids at the vertices of a tessellation
// (Li 2020, ch. 4).
#pragma once

#include <string>

#include "rampart/packing/packing.hpp"

namespace rampart::packing {

// Cuts every corner of every cell except those at the domain's corners.
// The cut at vertex V runs between the points at `fraction` of each
// adjacent edge's length from V, so the cells around V leave a k-gon void
// and every shared edge keeps its middle (1 - 2 fraction) as the contact.
// fraction in [0, 0.5); 0 returns the packing unchanged. Returns false
// (with `why`) for a fraction out of range, or one that leaves a cell an
// edge shorter than 1e-9 of the cell's size (the square root of its area)
// that min_edge does not merge: so short an edge has no direction
// (chamfer 1e-15 gives edges of 1e-16 m).
// min_edge (m) > 0: two consecutive vertices of a chamfered cell closer
// than it are merged into their midpoint (both cells sharing an edge merge
// the same pair, so they still meet exactly); an edge that vanishes gets
// index -1 in the contacts, whose segment then shrinks to that point; a
// merged corner moves a contact end by less than min_edge / 2, and the
// contact then follows cell a.
// Cutting 10 % off a 3 mm tessellation edge leaves 2.4 mm between its cut
// points, which Box2D would weld.
bool chamfer(const Packing& tessellation, double fraction, Packing* out,
             std::string* why, double min_edge = 0.0);

// (domain area - solid area) / solid area.
double void_ratio(const Packing& packing);

}  // namespace rampart::packing
