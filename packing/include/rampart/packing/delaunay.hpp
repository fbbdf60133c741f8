// The Delaunay triangulation of a point set (e.g. particle centroids, for
// local strain maps), as index triples into the input.
#pragma once

#include <array>
#include <vector>

#include "rampart/packing/geometry.hpp"

namespace rampart::packing {

// The finite Delaunay triangles of `points`, each counter-clockwise. Of
// coincident points only one takes part; fewer than three non-collinear
// points give no triangle.
std::vector<std::array<int, 3>> delaunay_triangles(
    const std::vector<Vec2>& points);

}  // namespace rampart::packing
