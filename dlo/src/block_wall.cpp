// Wall problems on in-situ packings for the rigid-block analysis.
#include "rampart/dlo/block_wall.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace rampart::dlo {
namespace {

bool is_coefficient(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

bool BlockWallOptions::validate(Invalid* why) const {
  if (condition != 'A' && condition != 'B')
    return refuse(why, "condition", condition, "must be A or B");
  if (!is_coefficient(friction))
    return refuse(why, "friction", friction, "must be finite and >= 0");
  // 1e9 Pa, as the continuum's bound (WallOptions): larger loads only
  // overflow the LP's costs.
  if (!(is_coefficient(cohesion) && cohesion <= 1e9))
    return refuse(why, "cohesion", cohesion, "must be in [0, 1e9] Pa");
  if (!is_coefficient(wall_friction))
    return refuse(why, "wall_friction", wall_friction,
                  "must be finite and >= 0");
  if (!std::isfinite(base_friction))
    return refuse(why, "base_friction", base_friction, "must be finite");
  if (!std::isfinite(right_friction))
    return refuse(why, "right_friction", right_friction, "must be finite");
  if (!(unit_weight > 0) || !std::isfinite(unit_weight))
    return refuse(why, "unit_weight", unit_weight, "must be finite and > 0");
  if (!std::isfinite(raise))
    return refuse(why, "raise", raise, "must be finite");
  if (!(is_coefficient(surcharge) && surcharge <= 1e9))
    return refuse(why, "surcharge", surcharge, "must be in [0, 1e9] Pa");
  return true;
}

bool block_wall_problem(const packing::Packing& pk, const BlockWallOptions& o,
                        BlockProblem* problem, BlockWallGeometry* geometry,
                        Invalid* why) {
  if (!o.validate(why)) return false;
  if (pk.cells.empty())
    return refuse(why, "packing",
                  "has no cells (give an in-situ packing, not a particle "
                  "list)");
  const packing::Rect& dom = pk.domain;
  BlockWallGeometry g;
  double solid = 0.0;
  BlockProblem p;
  p.unit_weight = o.unit_weight;
  for (const packing::ConvexPolygon& c : pk.cells) {
    p.blocks.push_back(c);
    solid += c.area();
  }
  g.particle_size =
      packing::mean_equivalent_diameter(packing::particles_from_cells(pk));
  g.raise = o.condition == 'B'
                ? (o.raise >= 0 ? o.raise : 5.0 * g.particle_size)
                : 0.0;
  g.retained_height = dom.height() - g.raise;
  // A raise the caller left to its default is named as such: the value
  // refused is then not one the user wrote.
  if (!(g.retained_height > 0))
    return refuse(why, "raise", g.raise,
                  std::string(o.raise >= 0 ? ""
                                           : "(the default, 5 mean cell "
                                             "sizes) ") +
                      "leaves no retained height in a packing " +
                      invalid_value_text(dom.height()) + " m high");
  g.bulk_unit_weight = o.unit_weight * solid / dom.area();
  const double mu_base = o.base_friction >= 0 ? o.base_friction : o.friction;
  const double mu_right = o.right_friction >= 0 ? o.right_friction : o.friction;
  const bool passive = o.mode == WallMode::kPassive;
  p.maximise = passive;
  p.driven_direction = {1, 0};  // the wall pushes the backfill along +x

  // Block-block interfaces: the part of the tessellation segment both
  // cells' facing edges still cover.
  for (const packing::Contact& c : pk.contacts) {
    if (c.edge_a < 0 || c.edge_b < 0) {
      ++g.dropped_interfaces;
      continue;
    }
    const Vec2 d = c.q - c.p;
    const double len = std::hypot(d.x, d.y);
    if (!(len > 0)) {
      ++g.dropped_interfaces;
      continue;
    }
    const Vec2 u = (1.0 / len) * d;
    auto span = [&](const packing::ConvexPolygon& cell, int edge) {
      const double s0 = dot(cell[edge] - c.p, u);
      const double s1 = dot(cell.at_cyclic(edge, 1) - c.p, u);
      return std::pair{std::min(s0, s1), std::max(s0, s1)};
    };
    const auto [a0, a1] = span(pk.cells[c.a], c.edge_a);
    const auto [b0, b1] = span(pk.cells[c.b], c.edge_b);
    const double lo = std::max({a0, b0, 0.0}), hi = std::min({a1, b1, len});
    if (!(hi - lo > 1e-9 * len)) {
      ++g.dropped_interfaces;
      continue;
    }
    BlockInterface f;
    f.a = c.a;
    f.b = c.b;
    f.p = c.p + lo * u;
    f.q = c.p + hi * u;
    f.normal = {-u.y, u.x};  // the segment runs counter-clockwise along a
    f.friction = o.friction;
    f.cohesion = o.cohesion;
    p.interfaces.push_back(f);
    ++g.block_interfaces;
  }

  // Boundary edges: cell edges lying along a domain side (within the skin
  // offset), projected onto it.
  const double tol = pk.skin + 1e-9 * (dom.width() + dom.height());
  for (std::size_t k = 0; k < pk.cells.size(); ++k) {
    const packing::ConvexPolygon& cell = pk.cells[k];
    for (std::size_t i = 0; i < cell.size(); ++i) {
      const Vec2 a = cell[i], b = cell.at_cyclic(i, 1);
      BlockInterface f;
      f.a = static_cast<int>(k);
      if (std::abs(a.x - dom.x0) <= tol && std::abs(b.x - dom.x0) <= tol) {
        // Left side, running downwards along a counter-clockwise cell.
        const double top = std::max(a.y, b.y), bottom = std::min(a.y, b.y);
        f.normal = {1, 0};
        auto add = [&](double y0, double y1, int body, double mu) {
          if (!(y1 - y0 > 1e-9 * dom.height())) return;
          BlockInterface w = f;
          w.b = body;
          w.p = {dom.x0, y1};
          w.q = {dom.x0, y0};
          w.friction = mu;
          p.interfaces.push_back(w);
          if (body == kDrivenBody) ++g.wall_contacts;
        };
        const double wall_base = dom.y0 + g.raise;
        add(std::max(bottom, wall_base), top, kDrivenBody, o.wall_friction);
        add(bottom, std::min(top, wall_base), kGroundBody, mu_base);
      } else if (std::abs(a.y - dom.y0) <= tol &&
                 std::abs(b.y - dom.y0) <= tol) {
        f.b = kGroundBody;
        f.p = {a.x, dom.y0};
        f.q = {b.x, dom.y0};
        f.normal = {0, 1};
        f.friction = mu_base;
        p.interfaces.push_back(f);
      } else if (std::abs(a.x - dom.x1) <= tol &&
                 std::abs(b.x - dom.x1) <= tol) {
        f.b = kGroundBody;
        f.p = {dom.x1, a.y};
        f.q = {dom.x1, b.y};
        f.normal = {-1, 0};
        f.friction = mu_right;
        p.interfaces.push_back(f);
      } else if (o.surcharge > 0 && std::abs(a.y - dom.y1) <= tol &&
                 std::abs(b.y - dom.y1) <= tol) {
        p.dead_loads.push_back({static_cast<int>(k),
                                {0.0, -o.surcharge * std::abs(b.x - a.x)},
                                0.5 * (a + b)});
      }
    }
  }
  if (g.wall_contacts == 0)
    return refuse(why, "packing",
                  "no cell touches the wall (the packing's left side above "
                  "the wall base): check the packing's domain");
  if (geometry) *geometry = g;
  *problem = std::move(p);
  return true;
}

double block_wall_K(double lambda, const BlockWallGeometry& g) {
  return 2.0 * lambda /
         (g.bulk_unit_weight * g.retained_height * g.retained_height);
}

}  // namespace rampart::dlo
