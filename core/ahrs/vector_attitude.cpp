#include "core/ahrs/vector_attitude.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>

namespace sins::ahrs {

namespace {

double cost(std::span<const VectorObservation> obs, const Eigen::Matrix3d& C) {
  double f = 0.0;
  for (const auto& o : obs)
    f += o.weight * (o.ref_nav.normalized() - C * o.meas_body.normalized()).squaredNorm();
  return f;
}

}  // namespace

GaussNewtonResult solveGaussNewton(std::span<const VectorObservation> obs, const Quat& q_start,
                                   const GaussNewtonOptions& options) {
  GaussNewtonResult result;
  Quat q = q_start.normalized();
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::Matrix3d C = q.toRotationMatrix();
    // Residual r_i = n_i - C b_i; with C <- C exp([d]x): dr/dd = C [b_i]x, so the normal
    // equations are sum (I - b b^T) d = sum b x (C^T n) (for unit b).
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& o : obs) {
      const Eigen::Vector3d b = o.meas_body.normalized();
      const Eigen::Vector3d n_body = C.transpose() * o.ref_nav.normalized();
      JtJ += o.weight * (Eigen::Matrix3d::Identity() - b * b.transpose());
      rhs += o.weight * b.cross(n_body);
    }
    // Small damping keeps the single-vector case (rank 2) solvable and stops round-off in the
    // right-hand side from turning about the unobservable axis; it slows the observable part by
    // a factor 1e-6 only, so convergence stays quadratic in practice.
    JtJ.diagonal().array() += 1e-6 * JtJ.trace();
    const Eigen::Vector3d delta = JtJ.ldlt().solve(rhs);
    q = (q * quatFromRotationVector(delta)).normalized();
    result.iterations = it + 1;
    if (!delta.allFinite())
      break;
    if (delta.norm() < options.tolerance_rad) {
      result.converged = true;
      break;
    }
  }
  result.q_nav_body = q;
  result.residual = cost(obs, q.toRotationMatrix());
  return result;
}

Quat solveWahbaSvd(std::span<const VectorObservation> obs) {
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  for (const auto& o : obs)
    B += o.weight * o.ref_nav.normalized() * o.meas_body.normalized().transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  return quatFromDcm(U * d.asDiagonal() * V.transpose());
}

}  // namespace sins::ahrs
