// Small-strain stiffness regressions of Li (2020), ch. 6, fitted to a set of
// biaxial runs by non-linear least squares (Levenberg–Marquardt):
//
//   eq 6.11  G0 = alpha (Mn - M0)^m sigma0^r        Mn mean coordination
//   eq 6.12  G0 = A (a - e)^2 / (1 + e) sigma0^n    e void ratio
//
// The residual is ln G0_model - ln G0_measured. G0 spans orders of
// magnitude across confining pressures and both laws are products of
// powers, so a log residual weighs every run by its relative misfit
// (plain residuals would let the highest pressure decide the fit) and
// makes the laws nearly linear in their parameters.
//
// Any consistent units work; alpha and A carry them (with G0 and sigma0
// in Pa, alpha is in Pa^(1-r) and A in Pa^(1-n)).
#pragma once

#include <string>
#include <vector>

#include "rampart/base/invalid.hpp"

namespace rampart::compare {

struct SmallStrainRun {
  double G0 = 0.0;            // small-strain shear modulus, > 0
  double sigma0 = 0.0;        // confining pressure, > 0, same unit family
  double coordination = 0.0;  // mean coordination number Mn (eq 6.11 only)
  double void_ratio = 0.0;    // e >= 0 (eq 6.12 only)
};

struct SmallStrainFitOptions {
  // Trial steps (accepted or not) before giving up; clean data takes < 30.
  int max_iterations = 200;
  // Stop when a step moves the internal parameters by less than this,
  // relative to their size; 1e-12 leaves the fit at rounding level.
  double step_tolerance = 1e-12;
  // Stop when every Jacobian column is within this cosine of orthogonal
  // to the residual vector (the least-squares optimality condition).
  double gradient_tolerance = 1e-10;

  bool validate(Invalid* why = nullptr) const;
};

// Why a fit ended; only kConverged gives usable parameters.
enum class FitStatus {
  kConverged,
  kInvalidOptions,
  kTooFewPoints,      // fewer than parameters + 1 runs: no error estimate
  kInvalidRun,        // non-finite or out-of-range value; message names it
  kNotIdentifiable,   // the runs do not pin every parameter down
  kIterationLimit,    // parameters hold the last iterate
  kNumericalFailure,  // the model could not be evaluated near the iterate
};

// Short name for reports: "converged", "invalid-options", "too-few-points",
// "invalid-run", "not-identifiable", "iteration-limit", "numerical-failure".
const char* fit_status_name(FitStatus status);

struct FitParameter {
  std::string name;
  double value = 0.0;
  // sqrt of the covariance diagonal s^2 (J^T J)^-1, s^2 = SSR/(points -
  // parameters), carried through the internal reparametrisation by the
  // delta method. A linearised estimate: for alpha and A (fitted as logs)
  // it is the relative error times the value.
  double standard_error = 0.0;
};

struct FitResult {
  bool ok = false;  // status == kConverged
  FitStatus status = FitStatus::kInvalidRun;
  std::string message;
  // eq 6.11: alpha, M0, m, r; eq 6.12: A, a, n.
  std::vector<FitParameter> parameters;
  // Row-major covariance of `parameters`: alpha, M0 and m are strongly
  // correlated, so the standard errors alone overstate what is unknown
  // about G0 itself.
  std::vector<double> covariance;
  double rms_residual = 0.0;  // sqrt(SSR/points) in ln G0: ~ relative misfit
  double r_squared = 0.0;     // of ln G0 about its mean
  int iterations = 0;
  int points = 0;
};

// eq 6.11. M0 is kept below the smallest Mn so every (Mn - M0) > 0.
FitResult fit_coordination_law(const std::vector<SmallStrainRun>& runs,
                               const SmallStrainFitOptions& options = {});

// eq 6.12. a is kept above the largest e so every (a - e) > 0.
FitResult fit_void_ratio_law(const std::vector<SmallStrainRun>& runs,
                             const SmallStrainFitOptions& options = {});

}  // namespace rampart::compare
