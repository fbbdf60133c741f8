// Second-order tensors of granular micromechanics in 2D (Li 2020, ch. 5):
// the fabric tensor of contact normals and principal values of a tensor.
#pragma once

#include <vector>

#include "rampart/packing/geometry.hpp"

namespace rampart::dem {

struct Tensor2 {
  double xx = 0, xy = 0, yx = 0, yy = 0;
};

// Principal values of the symmetric part of t,
//   v1,2 = (xx + yy)/2 +- sqrt((xx - yy)^2 + 4 s^2) / 2,  s = (xy + yx)/2
// (the factor 4 is what the eigenvalues of a symmetric tensor need; the
// source's printed formula omits it), and the major direction's angle
// from +x in degrees, (-90, 90].
struct Principal {
  double major = 0, minor = 0;
  double angle_deg = 0;
};
Principal principal(const Tensor2& t);

// Phi_ij = (1/N) sum n_i n_j over unit contact normals (eq 5.5-5.10):
// symmetric, trace 1 for any non-empty set. Zero for an empty set.
Tensor2 fabric_tensor(const std::vector<packing::Vec2>& normals);

}  // namespace rampart::dem
