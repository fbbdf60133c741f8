// Rigid-block limit analysis: assembly of the static LP, its solution and
// the mechanism from the duals (see blocks.hpp for the formulation).
//
// Units inside the LP: forces in units of the mean block weight W and
// lengths in units of L = sqrt(mean block area), so every coefficient is
// O(1) whatever the particle size or density and the backends' relative
// tolerances mean the same thing for every packing.
#include "rampart/dlo/blocks.hpp"

#include <chrono>
#include <cmath>
#include <string>

namespace rampart::dlo {
namespace {

Vec2 tangent_of(Vec2 n) { return {-n.y, n.x}; }

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

struct Scales {
  double weight = 1.0;  // N/m
  double length = 1.0;  // m
};

Scales scales_of(const BlockProblem& p) {
  double area = 0.0;
  for (const ConvexPolygon& b : p.blocks) area += b.area();
  area /= static_cast<double>(p.blocks.size());
  Scales s;
  s.length = std::sqrt(area);
  s.weight = area * p.unit_weight;
  return s;
}

// Row layout: 3 per block (x, y, moment), then the driven row if any
// interface touches the driven body, then one cohesion row per point of a
// cohesive interface.
struct Layout {
  int driven_row = -1;
  int rows = 0;
};

Layout layout_of(const BlockProblem& p) {
  Layout l;
  l.rows = 3 * static_cast<int>(p.blocks.size());
  for (const BlockInterface& f : p.interfaces)
    if (f.b == kDrivenBody) {
      l.driven_row = l.rows++;
      break;
    }
  return l;
}

// Column entries of a force `g` (LP units) acting at `x` on block a and
// its reaction on body b.
void add_force_entries(const BlockProblem& p, const Layout& l, const Scales& s,
                       const std::vector<Vec2>& centroid,
                       const BlockInterface& f, Vec2 x, Vec2 g,
                       std::vector<std::pair<int, double>>* e) {
  auto on_block = [&](int k, double sign) {
    const Vec2 arm = (1.0 / s.length) * (x - centroid[k]);
    e->push_back({3 * k, sign * g.x});
    e->push_back({3 * k + 1, sign * g.y});
    e->push_back({3 * k + 2, sign * cross(arm, g)});
  };
  on_block(f.a, 1.0);
  if (f.b >= 0) on_block(f.b, -1.0);
  if (f.b == kDrivenBody)
    e->push_back({l.driven_row, -dot(g, p.driven_direction)});
}

}  // namespace

bool BlockProblem::validate(Invalid* why) const {
  if (blocks.empty()) return refuse(why, "blocks", "the problem has none");
  if (!(unit_weight > 0) || !std::isfinite(unit_weight))
    return refuse(why, "unit_weight", unit_weight,
                  "must be a finite number > 0");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const ConvexPolygon& b = blocks[k];
    if (b.size() < 3 || !(b.signed_area() > 0) || !b.is_convex_ccw(1e-9))
      return refuse(why, "block " + std::to_string(k),
                    "is not a convex counter-clockwise polygon with "
                    "positive area");
  }
  const int n = static_cast<int>(blocks.size());
  std::vector<char> touched(blocks.size(), 0);
  for (std::size_t i = 0; i < interfaces.size(); ++i) {
    const BlockInterface& f = interfaces[i];
    const std::string where = "interface " + std::to_string(i);
    if (f.a < 0 || f.a >= n)
      return refuse(why, where + " block a", f.a, "is not a block index");
    if (f.b >= n || (f.b < 0 && f.b != kGroundBody && f.b != kDrivenBody) ||
        f.b == f.a)
      return refuse(why, where + " body b", f.b,
                    "must be another block, ground (-1) or the driven body "
                    "(-2)");
    if (!finite(f.p) || !finite(f.q) || !finite(f.normal) ||
        std::abs(std::hypot(f.normal.x, f.normal.y) - 1.0) > 1e-9)
      return refuse(why, where,
                    "end points must be finite and the normal a unit vector");
    if (!(f.friction >= 0) || !std::isfinite(f.friction))
      return refuse(why, where + " friction", f.friction,
                    "must be finite and >= 0");
    if (!(f.cohesion >= 0) || !std::isfinite(f.cohesion))
      return refuse(why, where + " cohesion", f.cohesion,
                    "must be finite and >= 0");
    touched[f.a] = 1;
    if (f.b >= 0) touched[f.b] = 1;
  }
  for (std::size_t k = 0; k < blocks.size(); ++k)
    if (!touched[k])
      return refuse(why, "block " + std::to_string(k) + " touches nothing",
                    "it cannot be in equilibrium");
  for (const auto* list : {&dead_loads, &live_loads})
    for (const BlockLoad& l : *list)
      if (l.block < 0 || l.block >= n || !finite(l.force) || !finite(l.point))
        return refuse(why, "load on block " + std::to_string(l.block),
                      "must name a block and have a finite force and point");
  if (!finite(driven_direction) ||
      std::abs(std::hypot(driven_direction.x, driven_direction.y) - 1.0) > 1e-9)
    return refuse(why, "driven_direction", "must be a unit vector");
  return true;
}

LpModel block_lp(const BlockProblem& p) {
  const Scales s = scales_of(p);
  Layout l = layout_of(p);
  std::vector<Vec2> centroid;
  centroid.reserve(p.blocks.size());
  for (const ConvexPolygon& b : p.blocks) centroid.push_back(b.centroid());

  int cohesive_points = 0;
  for (const BlockInterface& f : p.interfaces)
    cohesive_points += f.cohesion > 0 ? 2 : 0;
  LpModel m(l.rows + cohesive_points);

  // Right-hand side: minus the loads that do not scale with lambda.
  for (std::size_t k = 0; k < p.blocks.size(); ++k) {
    const double w = p.blocks[k].area() * p.unit_weight / s.weight;
    m.rhs[3 * k + 1] += w;  // weight (0, -w): rhs = -(0, -w)
  }
  for (const BlockLoad& d : p.dead_loads) {
    const Vec2 f = (1.0 / s.weight) * d.force;
    const Vec2 arm = (1.0 / s.length) * (d.point - centroid[d.block]);
    m.rhs[3 * d.block] -= f.x;
    m.rhs[3 * d.block + 1] -= f.y;
    m.rhs[3 * d.block + 2] -= cross(arm, f);
  }

  // Column 0: the load factor (force units of W).
  std::vector<std::pair<int, double>> e;
  if (l.driven_row >= 0) e.push_back({l.driven_row, 1.0});
  // lambda counts in units of W, so a live load's entries are its force as
  // given: lambda W times (force / W).
  for (const BlockLoad& v : p.live_loads) {
    const Vec2 f = v.force;
    const Vec2 arm = (1.0 / s.length) * (v.point - centroid[v.block]);
    e.push_back({3 * v.block, f.x});
    e.push_back({3 * v.block + 1, f.y});
    e.push_back({3 * v.block + 2, cross(arm, f)});
  }
  // A wall's push is a sum of compressive normal forces, so without live
  // loads lambda >= 0 and is kept a non-negative column: free columns cost
  // the interior-point solver accuracy (it regularises them), and on large
  // packings that decided whether it converged. Live loads may need a
  // negative lambda (a slope steeper than its friction angle).
  m.add_column(p.maximise ? -1.0 : 1.0, e,
               /*is_free=*/!p.live_loads.empty());

  int cohesion_row = l.rows;
  for (const BlockInterface& f : p.interfaces) {
    const Vec2 t = tangent_of(f.normal);
    const double half = 0.5 * std::hypot(f.q.x - f.p.x, f.q.y - f.p.y);
    for (Vec2 x : {f.p, f.q}) {
      for (double side : {1.0, -1.0}) {
        e.clear();
        add_force_entries(p, l, s, centroid, f, x,
                          f.normal + (side * f.friction) * t, &e);
        m.add_column(0.0, e);
      }
      if (f.cohesion > 0) {
        const double cap = f.cohesion * half / s.weight;
        for (double side : {1.0, -1.0}) {
          e.clear();
          add_force_entries(p, l, s, centroid, f, x, (side * cap) * t, &e);
          e.push_back({cohesion_row, 1.0});
          m.add_column(0.0, e);
        }
        m.add_column(0.0, {{cohesion_row, 1.0}});  // slack
        m.rhs[cohesion_row] = 1.0;
        ++cohesion_row;
      }
    }
  }
  return m;
}

BlockResult solve_blocks(const BlockProblem& p,
                         const BlockSolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BlockResult r;
  Invalid why;
  if (!p.validate(&why)) {
    r.call = LpCall::kInvalidProblem;
    r.invalid = why;
    r.message = "invalid block problem: " + why.message();
    return r;
  }
  auto solver = make_lp_solver(options.solver);
  if (!solver) {
    r.call = LpCall::kInvalidOptions;
    r.invalid = {"solver", options.solver, "must be ipm, glpk or ipopt"};
    r.message = "unknown LP solver \"" + options.solver + "\"";
    return r;
  }
  const LpModel m = block_lp(p);
  r.lp_rows = m.rows;
  r.lp_columns = m.columns();
  LpOptions lo;
  lo.tolerance = options.tolerance;
  lo.time_limit = options.time_limit;
  lo.max_iterations = options.max_iterations;
  lo.verbose = options.verbose;
  const LpSolution sol = solver->solve(m, lo);
  r.call = sol.call;
  r.invalid = sol.invalid;
  r.termination = sol.termination;
  r.lp_iterations = sol.iterations;
  const Scales s = scales_of(p);
  if (sol.termination == LpTermination::kInfeasible) {
    r.message =
        "no equilibrium for any load factor: some blocks cannot be held up "
        "by their contacts (" +
        sol.message + ")";
  } else if (sol.termination == LpTermination::kUnbounded) {
    r.message =
        p.maximise
            ? "no collapse mechanism: the load reaches the supports without "
              "any interface yielding (" +
                  sol.message + ")"
            : "the load factor is unbounded below (" + sol.message + ")";
  } else if (sol.termination != LpTermination::kOptimal) {
    r.message = sol.message;
  }
  if (r.ok()) {
    r.lambda = sol.x[0] * s.weight;
    // Velocities are minus the row multipliers (blocks.hpp); the moment
    // row's multiplier is omega L in LP units.
    r.motion.resize(p.blocks.size());
    for (std::size_t k = 0; k < p.blocks.size(); ++k) {
      r.motion[k].velocity = {-sol.y[3 * k], -sol.y[3 * k + 1]};
      r.motion[k].spin = -sol.y[3 * k + 2] / s.length;
    }
    const Layout l = layout_of(p);
    const Vec2 driven = l.driven_row >= 0
                            ? (-sol.y[l.driven_row]) * p.driven_direction
                            : Vec2{0, 0};
    r.driven_velocity = driven;
    auto velocity = [&](int body, Vec2 x) -> Vec2 {
      if (body == kGroundBody) return {0, 0};
      if (body == kDrivenBody) return driven;
      const BlockMotion& b = r.motion[body];
      const Vec2 c = p.blocks[body].centroid();
      return {b.velocity.x - b.spin * (x.y - c.y),
              b.velocity.y + b.spin * (x.x - c.x)};
    };
    r.interfaces.resize(p.interfaces.size());
    int col = 1;
    for (std::size_t i = 0; i < p.interfaces.size(); ++i) {
      const BlockInterface& f = p.interfaces[i];
      InterfaceResult& out = r.interfaces[i];
      const double half = 0.5 * std::hypot(f.q.x - f.p.x, f.q.y - f.p.y);
      for (int point = 0; point < 2; ++point) {
        const double a = sol.x[col++], b = sol.x[col++];
        out.normal_force += (a + b) * s.weight;
        out.shear_force += f.friction * (a - b) * s.weight;
        if (f.cohesion > 0) {
          const double cap = f.cohesion * half;
          out.shear_force += cap * (sol.x[col] - sol.x[col + 1]);
          col += 3;
        }
      }
      const Vec2 mid = 0.5 * (f.p + f.q);
      const Vec2 rel = velocity(f.a, mid) - velocity(f.b, mid);
      out.opening = dot(rel, f.normal);
      out.sliding = dot(rel, tangent_of(f.normal));
    }
  }
  r.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return r;
}

}  // namespace rampart::dlo
