#include "core/ahrs/seed_ekf.hpp"

#include <Eigen/Cholesky>

namespace sins::ahrs {

namespace {

/// Xi(q) with q (x) [0 w] = Xi(q) w (quaternion stored [w x y z]).
Eigen::Matrix<double, 4, 3> xiMatrix(const Eigen::Vector4d& q) {
  Eigen::Matrix<double, 4, 3> m;
  m << -q[1], -q[2], -q[3],  //
      q[0], -q[3], q[2],     //
      q[3], q[0], -q[1],     //
      -q[2], q[1], q[0];
  return m;
}

void normaliseQuat(Vector7d& x) {
  x.tail<4>().normalize();
}

void symmetrise(Matrix7d& P) {
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace

void seedPredict(SeedEkfState& s, double dt_s) {
  const Eigen::Vector3d w = s.x.head<3>();
  const Eigen::Vector4d q = s.x.tail<4>();
  // A = [I3 0; B D] with B = (T/2) Xi(q), D = I4 + (T/2) Omega(w); P' = A P A^T by blocks
  // (the identity rows cost nothing).
  const Eigen::Matrix<double, 4, 3> B = 0.5 * dt_s * xiMatrix(q);
  const Eigen::Matrix4d D = Eigen::Matrix4d::Identity() + 0.5 * dt_s * omegaMatrix(w);
  s.x.tail<4>() = D * q;
  normaliseQuat(s.x);
  Matrix7d AP;
  AP.topRows<3>() = s.P.topRows<3>();
  AP.bottomRows<4>() = B * s.P.topRows<3>() + D * s.P.bottomRows<4>();
  Matrix7d P;
  P.leftCols<3>() = AP.leftCols<3>();
  P.rightCols<4>() = AP.leftCols<3>() * B.transpose() + AP.rightCols<4>() * D.transpose();
  P.diagonal() += s.q_diag;
  s.P = P;
  symmetrise(s.P);
}

void seedUpdate(SeedEkfState& s, const Eigen::Vector3d& omega_meas, const Quat* q_obs) {
  if (q_obs != nullptr) {
    // H = I7: S = P + R (SPD), K = P S^-1, so K^T = S^-1 P: one Cholesky solve. Eq. 4 as
    // printed, P = (I - K) P, then symmetrised.
    Vector7d z;
    z.head<3>() = omega_meas;
    z.tail<4>() = quatToWxyz(*q_obs);
    Matrix7d S = s.P;
    S.diagonal() += s.r_diag;
    const Matrix7d K = S.llt().solve(s.P).transpose();
    s.x += K * (z - s.x);
    s.P -= K * s.P;
  } else {
    // H = [I3 0]: only the rate is observed.
    Eigen::Matrix3d S = s.P.block<3, 3>(0, 0);
    S.diagonal() += s.r_diag.head<3>();
    const Eigen::Matrix<double, 7, 3> K =
        S.llt().solve(s.P.block<3, 7>(0, 0)).transpose();  // P H^T S^-1
    s.x += K * (omega_meas - s.x.head<3>());
    s.P -= K * s.P.topRows<3>();
  }
  normaliseQuat(s.x);
  symmetrise(s.P);
}

}  // namespace sins::ahrs
