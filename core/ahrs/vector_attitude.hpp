#pragma once
// Attitude from vector observations: the article's eq. 8 solved by Gauss-Newton, and the
// closed-form Wahba solution (SVD) used for Earth-frame alignment and as a test reference.
#include <Eigen/Core>
#include <span>

#include "core/math/rotation.hpp"

namespace sins::ahrs {

/// A reference direction known in the navigation frame and measured in the body frame.
/// Both are normalised by the solvers; weight scales the pair's squared residual.
struct VectorObservation {
  Eigen::Vector3d ref_nav = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d meas_body = Eigen::Vector3d::UnitZ();
  double weight = 1.0;
};

struct GaussNewtonOptions {
  int max_iterations = 10;
  double tolerance_rad = 1e-9;  ///< stop when the rotation step is below this
};

struct GaussNewtonResult {
  Quat q_nav_body = Quat::Identity();
  int iterations = 0;
  double residual = 0.0;  ///< f(q) = sum w |ref - C(q) meas|^2 at the returned q
  bool converged = false;
};

/// Minimises eq. 8, f(q) = sum_i w_i |ref_nav_i - C_b^n(q) meas_body_i|^2, by Gauss-Newton from
/// q_start. The step is a rotation vector applied on the right (q <- q * exp(delta)), so q stays
/// a unit quaternion; with a single observation the unobservable rotation about it is left as in
/// q_start (minimum-norm step), which gives the article's gravity-only tilt correction.
GaussNewtonResult solveGaussNewton(std::span<const VectorObservation> observations,
                                   const Quat& q_start, const GaussNewtonOptions& options);

/// Closed-form least-squares attitude (Wahba's problem, SVD): the rotation C minimising
/// sum w |ref - C meas|^2. Needs two non-parallel observations. Result has w >= 0.
Quat solveWahbaSvd(std::span<const VectorObservation> observations);

}  // namespace sins::ahrs
