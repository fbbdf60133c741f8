// The characteristics net for the wall (see characteristics.hpp).
//
// Indexing: the "fan family" is the one whose lines leave the wall top
// into the backfill (dy/dx = tan(psi + f mu), f = +1 passive, -1 active);
// the "other family" starts at the surface points S_i = (i h, 0). Node
// (i, k) lies on other-family line i and fan-family line k: k = 0 is the
// Rankine zone's boundary, k = 1..M the fan, k > M the lines reflected
// from the wall; line i meets the wall at k = M + i. Line 0 is the wall
// top itself, one point carrying every fan direction.
#include "rampart/theory/characteristics.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "rampart/base/angles.hpp"
#include "rampart/theory/earth_pressure.hpp"

namespace rampart::theory {
namespace {

struct Node {
  double x = 0, y = 0, p = 0, psi = 0;
};

struct Net {
  double s = 0, t = 0, mu = 0, f = 1;  // sin phi, tan phi, mu, family sign
};

constexpr double kGamma = 1.0;  // K does not depend on it
constexpr int kMaxIterations = 60;
constexpr double kConverged = 1e-12;

// Node 3 from node a (same other-family line, previous fan line) and node
// b (same fan line, previous other-family line).
bool interior(const Net& n, const Node& a, const Node& b, Node* out) {
  Node c = a;
  c.psi = 0.5 * (a.psi + b.psi);
  c.p = 0.5 * (a.p + b.p);
  for (int it = 0; it < kMaxIterations; ++it) {
    const double a1 = 0.5 * (a.psi + c.psi) - n.f * n.mu;  // other family
    const double a2 = 0.5 * (b.psi + c.psi) + n.f * n.mu;  // fan family
    const double d1x = std::cos(a1), d1y = std::sin(a1);
    const double d2x = std::cos(a2), d2y = std::sin(a2);
    const double det = d1x * (-d2y) - d1y * (-d2x);
    if (std::abs(det) < 1e-300) return false;
    // a + s1 d1 = b + s2 d2
    const double rx = b.x - a.x, ry = b.y - a.y;
    const double s1 = (rx * (-d2y) - ry * (-d2x)) / det;
    Node next;
    next.x = a.x + s1 * d1x;
    next.y = a.y + s1 * d1y;
    const double pa = 0.5 * (a.p + c.p), pb = 0.5 * (b.p + c.p);
    const double r1 = a.p - n.f * 2 * n.t * pa * a.psi +
                      kGamma * ((next.y - a.y) - n.f * n.t * (next.x - a.x));
    const double r2 = b.p + n.f * 2 * n.t * pb * b.psi +
                      kGamma * ((next.y - b.y) + n.f * n.t * (next.x - b.x));
    const double denom = 2 * n.t * (pa + pb);
    if (!(denom > 0)) return false;
    next.psi = n.f * (r2 - r1) / denom;
    next.p = r1 + n.f * 2 * n.t * pa * next.psi;
    const double change = std::abs(next.psi - c.psi) +
                          std::abs(next.p - c.p) / (1.0 + std::abs(next.p)) +
                          std::abs(next.x - c.x) + std::abs(next.y - c.y);
    c = next;
    if (change < kConverged) break;
  }
  if (!std::isfinite(c.x + c.y + c.p + c.psi)) return false;
  *out = c;
  return true;
}

// The wall node of the other-family line through `a`: x = 0, psi = psi_w.
bool wall(const Net& n, const Node& a, double psi_w, Node* out) {
  Node c = a;
  c.psi = psi_w;
  for (int it = 0; it < kMaxIterations; ++it) {
    const double a1 = 0.5 * (a.psi + psi_w) - n.f * n.mu;
    const double cx = std::cos(a1);
    if (std::abs(cx) < 1e-300) return false;
    const double s1 = -a.x / cx;
    Node next;
    next.x = 0.0;
    next.y = a.y + s1 * std::sin(a1);
    next.psi = psi_w;
    const double pa = 0.5 * (a.p + c.p);
    next.p = a.p + n.f * 2 * n.t * pa * (psi_w - a.psi) +
             kGamma * ((next.y - a.y) - n.f * n.t * (next.x - a.x));
    const double change = std::abs(next.p - c.p) / (1.0 + std::abs(next.p)) +
                          std::abs(next.y - c.y);
    c = next;
    if (change < kConverged) break;
  }
  if (!std::isfinite(c.y + c.p) || !(c.y > 0)) return false;
  *out = c;
  return true;
}

}  // namespace

bool CharacteristicsOptions::validate(Invalid* why) const {
  if (surface_points < 2)
    return refuse(why, "surface_points", surface_points, "must be >= 2");
  if (fan_lines < 1) return refuse(why, "fan_lines", fan_lines, "must be >= 1");
  return true;
}

CharacteristicsResult sokolovskii(double phi_deg, double delta_deg,
                                  bool passive,
                                  const CharacteristicsOptions& o) {
  CharacteristicsResult r;
  Invalid why;
  if (!valid_friction_angles(phi_deg, delta_deg, &why) || !o.validate(&why)) {
    r.message = why.message();
    return r;
  }
  const double phi = rad(phi_deg);
  const double delta = rad(delta_deg);
  Net n;
  n.s = std::sin(phi);
  n.t = std::tan(phi);
  n.mu = 0.25 * std::numbers::pi - 0.5 * phi;
  n.f = passive ? 1.0 : -1.0;
  const double Delta = std::asin(std::min(1.0, std::sin(delta) / n.s));
  const double psi0 = passive ? 0.0 : 0.5 * std::numbers::pi;
  const double psi_w = passive ? 0.5 * (Delta + delta)
                               : 0.5 * std::numbers::pi + 0.5 * (Delta - delta);
  const int N = o.surface_points, M = o.fan_lines;

  // Line 0: the wall top, every fan direction at p = 0.
  std::vector<Node> previous(static_cast<std::size_t>(M) + 1);
  for (int k = 0; k <= M; ++k) previous[k].psi = psi0 + (psi_w - psi0) * k / M;
  // The Rankine zone boundary: the fan-family line from the wall top at
  // psi0, met by the other-family line from S_i.
  const double af = psi0 + n.f * n.mu, ao = psi0 - n.f * n.mu;
  const double mf_x = std::cos(af), mf_y = std::sin(af);
  const double mo_x = std::cos(ao), mo_y = std::sin(ao);
  const double rankine_p = 1.0 / (1.0 - n.s * std::cos(2 * psi0));
  for (int i = 1; i <= N; ++i) {
    std::vector<Node> line(static_cast<std::size_t>(M + i) + 1);
    // (0,0) + u (mf) = (i, 0) + v (mo)
    const double det = mf_x * (-mo_y) - mf_y * (-mo_x);
    const double u = (i * (-mo_y)) / det;
    line[0].x = u * mf_x;
    line[0].y = u * mf_y;
    line[0].psi = psi0;
    line[0].p = kGamma * line[0].y * rankine_p;
    for (int k = 1; k < M + i; ++k) {
      if (!interior(n, line[k - 1], previous[k], &line[k])) {
        r.message = "characteristics: the net folded at node (" +
                    std::to_string(i) + ", " + std::to_string(k) + ")";
        return r;
      }
    }
    if (!wall(n, line[M + i - 1], psi_w, &line[M + i])) {
      r.message = "characteristics: line " + std::to_string(i) +
                  " does not reach the wall below its top";
      return r;
    }
    const Node& w = line[M + i];
    const double K = w.p * (1.0 + n.s * std::cos(2 * psi_w)) / (kGamma * w.y);
    if (i == 1) r.K_shallow = K;
    r.K = K;
    r.nodes += M + i + 1;
    ++r.wall_nodes;
    previous = std::move(line);
  }
  r.ok = true;
  return r;
}

CharacteristicsConvergence characteristics_convergence(
    double phi_deg, double delta_deg, bool passive,
    const CharacteristicsOptions& options) {
  CharacteristicsConvergence c;
  c.coarse = sokolovskii(phi_deg, delta_deg, passive, options);
  CharacteristicsOptions fine = options;
  fine.surface_points *= 2;
  fine.fan_lines *= 2;
  c.fine = sokolovskii(phi_deg, delta_deg, passive, fine);
  if (c.coarse.ok && c.fine.ok)
    c.relative_change = std::abs(c.fine.K - c.coarse.K) / c.fine.K;
  return c;
}

}  // namespace rampart::theory
