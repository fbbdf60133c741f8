#include "rampart/packing/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <utility>

namespace rampart::packing {

std::vector<std::array<int, 3>> delaunay_triangles(
    const std::vector<Vec2>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
  std::vector<std::pair<K::Point_2, int>> in;
  in.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    in.emplace_back(K::Point_2(points[i].x, points[i].y), static_cast<int>(i));
  Delaunay dt;
  // Range insertion sorts the points spatially first; coincident points
  // share one vertex.
  dt.insert(in.begin(), in.end());
  std::vector<std::array<int, 3>> out;
  out.reserve(static_cast<std::size_t>(dt.number_of_faces()));
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    out.push_back(
        {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

}  // namespace rampart::packing
