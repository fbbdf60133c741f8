// Skin shrink (Li 2020, ch. 4): an inward offset of every cell so
// that Box2D polygons of that radius just touch.
#pragma once

#include <string>

#include "rampart/packing/packing.hpp"

namespace rampart::packing {

// Inward offset of a convex polygon by t >= 0 (the intersection of its
// edges' half-planes moved inward by t). Empty when t reaches the
// polygon's inscribed radius.
ConvexPolygon offset_inward(const ConvexPolygon& polygon, double t);

// Offsets every cell by `thickness`; neighbours end exactly 2t apart
// across their former shared edge. Contacts keep their tessellation
// segments; their edge indices refer to the shrunk edges on the offset
// lines (-1 where an edge vanished). Returns false (with `why`, naming
// the cell and its inscribed radius) when the skin would collapse a cell.
// min_edge (m) > 0: a shrunk cell's vertex closer than it to the previous
// one is dropped (offsetting shortens the edges between obtuse corners by
// more than the thickness; Box2D welds vertices closer than 2.5 mm).
bool shrink_by_skin(const Packing& packing, double thickness, Packing* out,
                    std::string* why, double min_edge = 0.0);

}  // namespace rampart::packing
