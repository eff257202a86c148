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
  Matrix7d A = Matrix7d::Identity();
  A.block<4, 4>(3, 3) += 0.5 * dt_s * omegaMatrix(w);
  A.block<4, 3>(3, 0) = 0.5 * dt_s * xiMatrix(q);
  s.x.tail<4>() = A.block<4, 4>(3, 3) * q;
  normaliseQuat(s.x);
  s.P = A * s.P * A.transpose();
  s.P.diagonal() += s.q_diag;
  symmetrise(s.P);
}

void seedUpdate(SeedEkfState& s, const Eigen::Vector3d& omega_meas, const Quat* q_obs) {
  if (q_obs != nullptr) {
    // H = I7: S = P + R, K = P S^-1 (S symmetric, so K^T = S^-1 P: one LDLT solve).
    Vector7d z;
    z.head<3>() = omega_meas;
    z.tail<4>() = quatToWxyz(*q_obs);
    Matrix7d S = s.P;
    S.diagonal() += s.r_diag;
    const Matrix7d K = S.ldlt().solve(s.P).transpose();
    s.x += K * (z - s.x);
    const Matrix7d IKH = Matrix7d::Identity() - K;
    s.P = IKH * s.P * IKH.transpose() + K * s.r_diag.asDiagonal() * K.transpose();
  } else {
    // H = [I3 0]: only the rate is observed.
    Eigen::Matrix3d S = s.P.block<3, 3>(0, 0);
    S.diagonal() += s.r_diag.head<3>();
    const Eigen::Matrix<double, 7, 3> K =
        S.ldlt().solve(s.P.block<3, 7>(0, 0)).transpose();  // P H^T S^-1
    s.x += K * (omega_meas - s.x.head<3>());
    Eigen::Matrix<double, 7, 7> IKH = Matrix7d::Identity();
    IKH.block<7, 3>(0, 0) -= K;
    s.P = IKH * s.P * IKH.transpose() + K * s.r_diag.head<3>().asDiagonal() * K.transpose();
  }
  normaliseQuat(s.x);
  symmetrise(s.P);
}

}  // namespace sins::ahrs
