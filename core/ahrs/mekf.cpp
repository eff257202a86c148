#include "core/ahrs/mekf.hpp"

#include <algorithm>
#include <cmath>

namespace sins::ahrs {

namespace {

/// K = P H^T S^-1 for a small SPD S, through its Cholesky factor S = L L^T (fixed sizes, no
/// heap; Eigen's LDLT takes its generic blocked path for a 3x6 right-hand side).
template <int M>
Eigen::Matrix<double, 6, M> kalmanGain(const Eigen::Matrix<double, 6, M>& PHt,
                                       const Eigen::Matrix<double, M, M>& S) {
  if constexpr (M == 1) {
    return PHt / S(0, 0);  // scalar innovation: a division is the solve
  } else {
    Eigen::Matrix<double, M, M> L = Eigen::Matrix<double, M, M>::Zero();
    for (int j = 0; j < M; ++j) {
      double d = S(j, j);
      for (int k = 0; k < j; ++k)
        d -= L(j, k) * L(j, k);
      L(j, j) = std::sqrt(std::max(d, 1e-300));
      for (int i = j + 1; i < M; ++i) {
        double v = S(i, j);
        for (int k = 0; k < j; ++k)
          v -= L(i, k) * L(j, k);
        L(i, j) = v / L(j, j);
      }
    }
    // K^T = S^-1 (P H^T)^T: forward then backward substitution, column by column.
    Eigen::Matrix<double, M, 6> Kt = PHt.transpose();
    for (int c = 0; c < 6; ++c) {
      for (int i = 0; i < M; ++i) {
        for (int k = 0; k < i; ++k)
          Kt(i, c) -= L(i, k) * Kt(k, c);
        Kt(i, c) /= L(i, i);
      }
      for (int i = M - 1; i >= 0; --i) {
        for (int k = i + 1; k < M; ++k)
          Kt(i, c) -= L(k, i) * Kt(k, c);
        Kt(i, c) /= L(i, i);
      }
    }
    return Kt.transpose();
  }
}

template <int M>
void applyUpdate(MekfState& s, const Eigen::Matrix<double, M, 6>& H,
                 const Eigen::Matrix<double, M, 1>& innovation,
                 const Eigen::Matrix<double, M, M>& R) {
  using MatMM = Eigen::Matrix<double, M, M>;
  const Eigen::Matrix<double, 6, M> PHt = s.P * H.transpose();
  const MatMM S = H * PHt + R;
  const Eigen::Matrix<double, 6, M> K = kalmanGain<M>(PHt, S);
  const Eigen::Matrix<double, 6, 1> dx = K * innovation;
  s.q_nav_body = (s.q_nav_body * quatFromRotationVector(dx.head<3>())).normalized();
  s.bias_rad_s += dx.tail<3>();
  // Joseph form (I - K H) P (I - K H)^T + K R K^T, expanded: P - K H P - (K H P)^T + K S K^T
  // with H P = (P H^T)^T and S = H P H^T + R (the same for any K, at a third of the products).
  const Matrix6d KHP = K * PHt.transpose();
  s.P = s.P - KHP - KHP.transpose() + K * S * K.transpose();
  s.P = 0.5 * (s.P + s.P.transpose()).eval();
}

}  // namespace

void mekfPredict(MekfState& s, const Eigen::Vector3d& omega, double dt, double gyro_nd,
                 double bias_rw) {
  const Quat dq = quatFromRotationVector(omega * dt);
  s.q_nav_body = (s.q_nav_body * dq).normalized();
  // dtheta_k = R(omega dt)^T dtheta_{k-1} - dt * db.
  Matrix6d F = Matrix6d::Identity();
  F.block<3, 3>(0, 0) = dq.toRotationMatrix().transpose();
  F.block<3, 3>(0, 3) = -dt * Eigen::Matrix3d::Identity();
  s.P = F * s.P * F.transpose();
  s.P.diagonal().head<3>().array() += gyro_nd * gyro_nd * dt;
  s.P.diagonal().tail<3>().array() += bias_rw * bias_rw * dt;
  s.P = 0.5 * (s.P + s.P.transpose()).eval();
}

void mekfUpdateGravity(MekfState& s, const Eigen::Vector3d& acc_body, const Eigen::Vector3d& up_nav,
                       double var) {
  const Eigen::Matrix3d C = s.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d h = C.transpose() * up_nav;  // predicted up in body
  // C_true^T n = (I - [dtheta]x) C^T n = h + [h]x dtheta.
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.block<3, 3>(0, 0) = skew(h);
  const Eigen::Vector3d innovation = acc_body.normalized() - h;
  applyUpdate<3>(s, H, innovation, Eigen::Matrix3d::Identity() * var);
}

namespace {

/// e and its Jacobian H (1x6): e = angle that rotates the reference onto the measured field about
/// up. If the estimate is rotated by eps about up (C = Rz(eps) C_true) then e = eps; with
/// C_true = C exp(dtheta), eps = -up^T C dtheta.
bool headingInnovation(const MekfState& s, const Eigen::Vector3d& mag_body,
                       const Eigen::Vector3d& mag_ref_nav, const Eigen::Vector3d& up_nav, double* e,
                       Eigen::Matrix<double, 1, 6>* H) {
  const Eigen::Matrix3d C = s.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d m_nav = C * mag_body.normalized();
  const Eigen::Vector3d r_nav = mag_ref_nav.normalized();
  const Eigen::Vector3d m_h = m_nav - m_nav.dot(up_nav) * up_nav;
  const Eigen::Vector3d r_h = r_nav - r_nav.dot(up_nav) * up_nav;
  constexpr double kMinHorizontal = 0.05;  // |horizontal| of a unit field: dip < 87 deg
  if (m_h.norm() < kMinHorizontal || r_h.norm() < kMinHorizontal)
    return false;
  *e = std::atan2(r_h.cross(m_h).dot(up_nav), r_h.dot(m_h));
  H->setZero();
  H->block<1, 3>(0, 0) = -(up_nav.transpose() * C);
  return true;
}

}  // namespace

HeadingInnovation mekfHeadingInnovation(const MekfState& s, const Eigen::Vector3d& mag_body,
                                        const Eigen::Vector3d& mag_ref_nav,
                                        const Eigen::Vector3d& up_nav) {
  HeadingInnovation hi;
  Eigen::Matrix<double, 1, 6> H;
  hi.horizontal = headingInnovation(s, mag_body, mag_ref_nav, up_nav, &hi.innovation_rad, &H);
  if (hi.horizontal)
    hi.predicted_var = (H * s.P * H.transpose())(0, 0);
  return hi;
}

HeadingUpdate mekfUpdateHeading(MekfState& s, const Eigen::Vector3d& mag_body,
                                const Eigen::Vector3d& mag_ref_nav, const Eigen::Vector3d& up_nav,
                                double var) {
  double e = 0.0;
  Eigen::Matrix<double, 1, 6> H;
  if (!headingInnovation(s, mag_body, mag_ref_nav, up_nav, &e, &H))
    return HeadingUpdate::kNoHorizontal;
  Eigen::Matrix<double, 1, 1> innovation;
  innovation << e;  // z - h(0), with h(dtheta) = H dtheta
  Eigen::Matrix<double, 1, 1> R;
  R << var;
  applyUpdate<1>(s, H, innovation, R);
  return HeadingUpdate::kUsed;
}

void mekfUpdateRestBias(MekfState& s, const Eigen::Vector3d& gyro_meas, double var) {
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d innovation = gyro_meas - s.bias_rad_s;
  applyUpdate<3>(s, H, innovation, Eigen::Matrix3d::Identity() * var);
}

}  // namespace sins::ahrs
