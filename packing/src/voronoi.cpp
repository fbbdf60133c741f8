#include "rampart/packing/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>
#include <utility>

namespace rampart::packing {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
using Point = K::Point_2;

// Domain edges in a fixed order; a mirror's id encodes its seed and edge.
enum Side { kLeft = 0, kBottom = 1, kRight = 2, kTop = 3 };

int mirror_id(int seed, int side) { return -(1 + 4 * seed + side); }

Vec2 mirror(Vec2 p, const Rect& d, int side) {
  switch (side) {
    case kLeft:
      return {2 * d.x0 - p.x, p.y};
    case kBottom:
      return {p.x, 2 * d.y0 - p.y};
    case kRight:
      return {2 * d.x1 - p.x, p.y};
    default:
      return {p.x, 2 * d.y1 - p.y};
  }
}

// How far p lies beyond the given edge (positive outside the domain).
double beyond(Vec2 p, const Rect& d, int side) {
  switch (side) {
    case kLeft:
      return d.x0 - p.x;
    case kBottom:
      return d.y0 - p.y;
    case kRight:
      return p.x - d.x1;
    default:
      return p.y - d.y1;
  }
}

Vec2 to_vec(const Point& p) { return {p.x(), p.y()}; }

// Circumcentre in plain doubles, about the first vertex for accuracy. A
// flat triangle gives a non-finite point instead of CGAL's assertion.
Vec2 circumcentre(const Delaunay::Face_handle& f) {
  const Vec2 a = to_vec(f->vertex(0)->point());
  const Vec2 ab = to_vec(f->vertex(1)->point()) - a;
  const Vec2 ac = to_vec(f->vertex(2)->point()) - a;
  const double d = 2.0 * cross(ab, ac);
  const double ab2 = dot(ab, ab), ac2 = dot(ac, ac);
  return a + Vec2{(ac.y * ab2 - ab.y * ac2) / d, (ab.x * ac2 - ac.x * ab2) / d};
}

Delaunay triangulate(const std::vector<Vec2>& pts,
                     const std::vector<int>& ids) {
  std::vector<std::pair<Point, int>> in;
  in.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    in.emplace_back(Point(pts[i].x, pts[i].y), ids[i]);
  Delaunay dt;
  dt.insert(in.begin(), in.end());
  return dt;
}

// Seeds to drop: exact duplicates (which the triangulation does not
// insert) and seeds closer than `tol` to another, the higher index going.
// The nearest neighbour of a point is a Delaunay neighbour, so checking
// Delaunay edges finds every close pair. A chain of near-duplicates keeps
// only its lowest index: a tight cluster of seeds becomes one cell.
std::vector<char> coincident_seeds(const Delaunay& dt,
                                   const std::vector<Vec2>& seeds, double tol) {
  std::vector<char> drop(seeds.size(), 1);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    drop[static_cast<std::size_t>(v->info())] = 0;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const int a = f->vertex(Delaunay::cw(i))->info();
    const int b = f->vertex(Delaunay::ccw(i))->info();
    if (distance(seeds[a], seeds[b]) < tol) drop[std::max(a, b)] = 1;
  }
  return drop;
}

// Which edges each seed's unconfined Voronoi cell reaches past, from the
// triangulation of the seeds alone: a cell crossing an edge needs its
// mirror image there so the edge itself becomes a Voronoi edge. Extra
// mirrors are harmless (inside the domain a seed is always nearer than
// any mirror image), so the test is generous.
std::vector<std::array<bool, 4>> sides_to_mirror(const Delaunay& dt,
                                                 std::size_t n, const Rect& d) {
  std::vector<std::array<bool, 4>> need(n, {false, false, false, false});
  if (dt.dimension() < 2) {
    for (auto& s : need) s = {true, true, true, true};
    return need;
  }
  const double diag = std::hypot(d.width(), d.height());
  const double slack = 1e-9 * diag;
  const Vec2 centre{0.5 * (d.x0 + d.x1), 0.5 * (d.y0 + d.y1)};
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Vec2 c = circumcentre(f);
    // A far or non-finite circumcentre comes from a nearly flat triangle
    // (nearly collinear seeds), whose direction rounding cannot be
    // trusted: mirror its seeds about every edge.
    const bool far = !(distance(c, centre) < 2.0 * diag);
    for (int side = 0; side < 4; ++side) {
      if (!far && beyond(c, d, side) < -slack) continue;
      for (int k = 0; k < 3; ++k)
        need[static_cast<std::size_t>(f->vertex(k)->info())][side] = true;
    }
  }
  // Hull seeds have unbounded cells, which may cross any edge.
  auto circ = dt.incident_vertices(dt.infinite_vertex());
  const auto start = circ;
  do {
    need[static_cast<std::size_t>(circ->info())] = {true, true, true, true};
  } while (++circ != start);
  return need;
}

// Union-find over Voronoi vertex indices.
struct Merger {
  std::vector<int> parent;
  explicit Merger(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Which domain edges a vertex lies on (bit k for Side k).
int sides_of(Vec2 v, const Rect& d) {
  return (v.x == d.x0 ? 1 << kLeft : 0) | (v.y == d.y0 ? 1 << kBottom : 0) |
         (v.x == d.x1 ? 1 << kRight : 0) | (v.y == d.y1 ? 1 << kTop : 0);
}

bool fail(TessellationReport* report, std::string why, std::string option = {});

// Moves every merged group of vertices to one point: the mean of the
// group, or the member on the domain's edges when there is one, so merged
// boundary vertices stay on the boundary. A group spanning two edges
// without its corner cannot be placed on both: that is an error.
bool place_merged_vertices(Merger* merger, std::vector<Vec2>* vertex,
                           const Rect& d, TessellationReport* report) {
  const std::size_t n = vertex->size();
  std::vector<Vec2> sum(n, Vec2{0, 0});
  std::vector<int> count(n, 0), sides(n, 0), anchor(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = merger->find(static_cast<int>(i));
    sum[r] = sum[r] + (*vertex)[i];
    ++count[r];
    const int s = sides_of((*vertex)[i], d);
    sides[r] |= s;
    if (s != 0 &&
        (anchor[r] < 0 || std::popcount(static_cast<unsigned>(s)) >
                              std::popcount(static_cast<unsigned>(
                                  sides_of((*vertex)[anchor[r]], d)))))
      anchor[r] = static_cast<int>(i);
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (count[r] < 2) continue;
    if (anchor[r] < 0) {
      (*vertex)[r] = (1.0 / count[r]) * sum[r];
      continue;
    }
    if (sides_of((*vertex)[anchor[r]], d) != sides[r])
      return fail(report,
                  "min_edge: merged vertices near a corner of the domain lie "
                  "on two edges; use a smaller min_edge",
                  "min_edge");
    (*vertex)[r] = (*vertex)[anchor[r]];
  }
  return true;
}

bool fail(TessellationReport* report, std::string why, std::string option) {
  if (report) {
    report->ok = false;
    report->error = std::move(why);
    report->option = std::move(option);
  }
  return false;
}

// Step 4 of tessellate: Voronoi vertices, one per face touching a real seed,
// snapped onto the edges they belong to. Each face's info() becomes the
// index of its vertex (-1: none).
bool voronoi_vertices(const Rect& domain, double snap, Delaunay* dt,
                      std::vector<Vec2>* vertex, TessellationReport* report) {
  vertex->reserve(2 * dt->number_of_vertices());
  for (auto f = dt->all_faces_begin(); f != dt->all_faces_end(); ++f) {
    f->info() = -1;
    if (dt->is_infinite(f)) continue;
    bool touches_real = false;
    for (int k = 0; k < 3; ++k) touches_real |= f->vertex(k)->info() >= 0;
    if (!touches_real) continue;
    Vec2 c = circumcentre(f);
    if (!std::isfinite(c.x) || !std::isfinite(c.y))
      return fail(report,
                  "a Voronoi vertex could not be computed (degenerate seeds)");
    if (std::abs(c.x - domain.x0) <= snap) c.x = domain.x0;
    if (std::abs(c.x - domain.x1) <= snap) c.x = domain.x1;
    if (std::abs(c.y - domain.y0) <= snap) c.y = domain.y0;
    if (std::abs(c.y - domain.y1) <= snap) c.y = domain.y1;
    f->info() = static_cast<int>(vertex->size());
    vertex->push_back(c);
  }
  return true;
}

// Zero-length Voronoi edges (co-circular seeds), and edges shorter than the
// requested minimum, collapse to one vertex.
bool collapse_short_edges(const Delaunay& dt, const Rect& domain,
                          double merge_tol, double min_edge, Merger* merger,
                          std::vector<Vec2>* vertex,
                          TessellationReport* report) {
  const double collapse = std::max(merge_tol, min_edge);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const int a = e->first->info();
    const int b = e->first->neighbor(e->second)->info();
    if (a >= 0 && b >= 0 && distance((*vertex)[a], (*vertex)[b]) <= collapse)
      merger->unite(a, b);
  }
  return !(min_edge > merge_tol) ||
         place_merged_vertices(merger, vertex, domain, report);
}

// The merged Voronoi vertices around seed vertex v, counter-clockwise, and
// for each the last face of its group around v (the face whose vertex the
// cell edge leaves). False on an unbounded cell.
bool cell_corners(const Delaunay& dt, Delaunay::Vertex_handle v, Merger* merger,
                  std::vector<int>* poly_ids,
                  std::vector<Delaunay::Face_handle>* last_face) {
  poly_ids->clear();
  last_face->clear();
  auto fc = dt.incident_faces(v);
  const auto first = fc;
  do {
    if (dt.is_infinite(fc)) return false;
    // Faces around v with one merged vertex form a group; the cell edge
    // leaves the group from its last face.
    const int id = merger->find(fc->info());
    if (poly_ids->empty() || poly_ids->back() != id) {
      poly_ids->push_back(id);
      last_face->push_back(fc);
    } else {
      last_face->back() = fc;
    }
  } while (++fc != first);
  if (poly_ids->size() > 1 && poly_ids->front() == poly_ids->back()) {
    poly_ids->pop_back();
    last_face->pop_back();
  }
  return true;
}

// What building the cells leaves for the contacts, and the lists reused
// from cell to cell. Owned by tessellate so that they live (and are freed)
// just as they would as its locals.
struct CellScratch {
  std::vector<char> built;      // per seed: its cell was built
  std::vector<int> edge_after;  // see build_cells
  std::vector<int> poly_ids;    // merged vertex ids around one seed
  std::vector<Delaunay::Face_handle> last_face;  // edge k leaves its vertex
};

// Step 5: cells, the Voronoi vertices around each seed, counter-clockwise.
// Seeds are visited in the triangulation's storage order, which follows its
// spatial sort: far fewer cache misses than visiting by index.
// edge_after[3 f + s] is the cell edge that leaves the Voronoi vertex of
// face f, in the cell of the face's vertex s (-1: no such edge).
bool build_cells(const Delaunay& dt, const std::vector<Vec2>& vertex,
                 double merge_tol, double min_edge, Merger* merger,
                 CellScratch* scratch, Packing* packing,
                 TessellationReport* report) {
  const int n = static_cast<int>(packing->seeds.size());
  packing->cells.resize(static_cast<std::size_t>(n));
  std::vector<char>& built = scratch->built;
  std::vector<int>& edge_after = scratch->edge_after;
  std::vector<int>& poly_ids = scratch->poly_ids;
  std::vector<Delaunay::Face_handle>& last_face = scratch->last_face;
  built.assign(static_cast<std::size_t>(n), 0);
  edge_after.assign(3 * vertex.size(), -1);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end();
       ++v) {
    const int i = v->info();
    if (i < 0) continue;
    built[i] = 1;
    if (!cell_corners(dt, v, merger, &poly_ids, &last_face))
      return fail(report,
                  "seed " + std::to_string(i) + " has an unbounded cell");
    std::vector<Vec2> poly;
    poly.reserve(poly_ids.size());
    for (int id : poly_ids) poly.push_back(vertex[merger->find(id)]);
    packing->cells[i] = ConvexPolygon(std::move(poly));
    // Merging short edges moves vertices by up to min_edge: a cell that
    // loses its convexity (or collapses) cannot be a particle.
    if (min_edge > merge_tol && !packing->cells[i].is_convex_ccw(1e-9))
      return fail(report,
                  "min_edge = " + std::to_string(min_edge) + " m: cell " +
                      std::to_string(i) +
                      " would lose its convexity or vanish; use a smaller "
                      "min_edge",
                  "min_edge");
    for (std::size_t k = 0; k < last_face.size(); ++k) {
      const auto& f = last_face[k];
      edge_after[3 * f->info() + f->index(v)] = static_cast<int>(k);
    }
  }
  for (int i = 0; i < n; ++i)
    if (!built[i])
      return fail(report, "seed " + std::to_string(i) +
                              " vanished from the triangulation");
  return true;
}

// Step 6: contacts, one per Delaunay edge between two seeds whose dual
// Voronoi edge survived merging. Face f is (a, c, b) counter-clockwise with
// edge (a, b) opposite c; around b, the edge towards a leaves f's vertex;
// around a, the edge towards b leaves the vertex of the face g across
// (a, b).
bool build_contacts(const Delaunay& dt, const std::vector<int>& edge_after,
                    Packing* packing, TessellationReport* report) {
  packing->contacts.reserve(3 * packing->seeds.size());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int j = e->second;
    const auto g = f->neighbor(j);
    const auto va = f->vertex(Delaunay::ccw(j));
    const auto vb = f->vertex(Delaunay::cw(j));
    int a = va->info(), b = vb->info();
    if (a < 0 || b < 0) continue;
    int ea = edge_after[3 * g->info() + g->index(va)];
    int eb = edge_after[3 * f->info() + Delaunay::cw(j)];
    if (ea < 0 && eb < 0) continue;  // a zero-length Voronoi edge
    if (ea < 0 || eb < 0)
      return fail(report, "cells " + std::to_string(a) + " and " +
                              std::to_string(b) +
                              " disagree on their shared edge");
    if (a > b) {
      std::swap(a, b);
      std::swap(ea, eb);
    }
    const ConvexPolygon& cell = packing->cells[a];
    packing->contacts.push_back(
        {a, b, ea, eb, cell[ea], cell.at_cyclic(ea, 1)});
  }
  return true;
}

}  // namespace

Packing tessellate(const Rect& domain, const std::vector<Vec2>& input_seeds,
                   const TessellationOptions& options,
                   TessellationReport* report) {
  TessellationReport local;
  if (!report) report = &local;
  *report = {};
  Packing packing;
  packing.domain = domain;
  if (!(domain.width() > 0 && domain.height() > 0) ||
      !std::isfinite(domain.area())) {
    fail(report, "domain must have positive, finite width and height");
    return packing;
  }
  if (input_seeds.empty()) {
    fail(report, "at least one seed is needed");
    return packing;
  }
  const double diag = std::hypot(domain.width(), domain.height());
  const double merge_tol = options.merge_tolerance * diag;
  const double clearance = options.boundary_clearance * diag;

  // 1. Seeds inside the domain, kept off its edges.
  std::vector<Vec2> seeds = input_seeds;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    Vec2& s = seeds[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
      fail(report, "seed " + std::to_string(i) + " is not finite");
      return packing;
    }
    for (int side = 0; side < 4; ++side) {
      if (beyond(s, domain, side) > clearance) {
        fail(report, "seed " + std::to_string(i) + " lies outside the domain");
        return packing;
      }
    }
    const Vec2 moved{
        std::clamp(s.x, domain.x0 + clearance, domain.x1 - clearance),
        std::clamp(s.y, domain.y0 + clearance, domain.y1 - clearance)};
    if (!(moved == s)) {
      s = moved;
      ++report->moved_seeds;
    }
  }

  // 2. Coincident seeds merge into one cell; the triangulation is rebuilt
  // only if some were dropped.
  std::vector<int> ids(seeds.size());
  std::iota(ids.begin(), ids.end(), 0);
  Delaunay dt = triangulate(seeds, ids);
  const std::vector<char> drop = coincident_seeds(dt, seeds, merge_tol);
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (!drop[i]) packing.seeds.push_back(seeds[i]);
  const int n = static_cast<int>(packing.seeds.size());
  report->merged_seeds = static_cast<int>(seeds.size()) - n;
  if (report->merged_seeds > 0) {
    ids.resize(static_cast<std::size_t>(n));
    dt = triangulate(packing.seeds, ids);
  }

  // 3. Mirrors about the edges that cells reach, inserted next to their
  // seeds (the seed's face is a good place to start the point location).
  const auto need = sides_to_mirror(dt, packing.seeds.size(), domain);
  std::vector<Delaunay::Face_handle> near(static_cast<std::size_t>(n));
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    near[v->info()] = v->face();
  for (int i = 0; i < n; ++i) {
    for (int side = 0; side < 4; ++side) {
      if (!need[i][side]) continue;
      const Vec2 m = mirror(packing.seeds[i], domain, side);
      const auto v = dt.insert(Point(m.x, m.y), near[i]);
      v->info() = mirror_id(i, side);
      ++report->mirror_seeds;
    }
  }

  // 4. Voronoi vertices, short edges collapsed.
  std::vector<Vec2> vertex;
  if (!voronoi_vertices(domain, merge_tol, &dt, &vertex, report))
    return packing;
  Merger merger(vertex.size());
  if (!collapse_short_edges(dt, domain, merge_tol, options.min_edge, &merger,
                            &vertex, report))
    return packing;

  // 5. Cells, and 6. the contacts between them; a failure in either
  // returns no cells.
  CellScratch scratch;
  if (!build_cells(dt, vertex, merge_tol, options.min_edge, &merger, &scratch,
                   &packing, report) ||
      !build_contacts(dt, scratch.edge_after, &packing, report)) {
    packing.cells.clear();
    return packing;
  }
  return packing;
}

}  // namespace rampart::packing
