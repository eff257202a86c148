#pragma once
// The article's attitude EKF (eq. 3-7): state x = [omega(3) q(4)], observation z = [omega q]
// with H = I7 (or [I3 0] when no attitude observation is available).
#include <Eigen/Core>

#include "core/math/rotation.hpp"

namespace sins::ahrs {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

struct SeedEkfState {
  Vector7d x = (Vector7d() << 0, 0, 0, 1, 0, 0, 0).finished();  ///< [omega rad/s, q w x y z]
  Matrix7d P = Matrix7d::Identity() * 1e-4;
  Vector7d q_diag = Vector7d::Constant(1e-6);  ///< process noise Q (diagonal)
  Vector7d r_diag = Vector7d::Constant(1e-6);  ///< observation noise R (diagonal)

  Eigen::Vector3d omega() const { return x.head<3>(); }
  Quat q() const { return quatFromWxyz(x.tail<4>()); }
};

/// Steps 6-7: x <- A x with q_{k+1} = q_k + (T/2) Omega(omega_k) q_k, omega_{k+1} = omega_k;
/// P <- A P A^T + Q with A the Jacobian of that map. q is normalised afterwards.
void seedPredict(SeedEkfState& s, double dt_s);

/// Steps 1-3 with z = [omega q] (q_obs non-null, H = I7) or z = omega (H = [I3 0]). The gain is
/// K = P H^T (H P H^T + R)^-1 through one Cholesky factorisation of S = H P H^T + R (K itself is
/// never formed); P = (I - K H) P (eq. 4), exactly symmetric; q is normalised. Should S not be
/// positive definite (a corrupt P), the correction is skipped and only q is normalised.
void seedUpdate(SeedEkfState& s, const Eigen::Vector3d& omega_meas_rad_s, const Quat* q_obs);

}  // namespace sins::ahrs
