#include "rampart/dem/tensors.hpp"

#include <cmath>

#include "rampart/base/angles.hpp"

namespace rampart::dem {

Principal principal(const Tensor2& t) {
  const double s = 0.5 * (t.xy + t.yx);
  const double mean = 0.5 * (t.xx + t.yy);
  const double radius =
      0.5 * std::sqrt((t.xx - t.yy) * (t.xx - t.yy) + 4 * s * s);
  Principal p;
  p.major = mean + radius;
  p.minor = mean - radius;
  // tan(2 theta) = 2 s / (xx - yy) for the major direction.
  double angle = deg(0.5 * std::atan2(2 * s, t.xx - t.yy));
  if (angle <= -90.0) angle += 180.0;
  p.angle_deg = angle;
  return p;
}

Tensor2 fabric_tensor(const std::vector<packing::Vec2>& normals) {
  Tensor2 f;
  if (normals.empty()) return f;
  for (const packing::Vec2& n : normals) {
    f.xx += n.x * n.x;
    f.xy += n.x * n.y;
    f.yy += n.y * n.y;
  }
  const double inv = 1.0 / static_cast<double>(normals.size());
  f.xx *= inv;
  f.xy *= inv;
  f.yy *= inv;
  f.yx = f.xy;
  return f;
}

}  // namespace rampart::dem
