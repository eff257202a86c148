#include "core/ahrs/mekf.hpp"

#include <algorithm>
#include <cmath>

namespace sins::ahrs {

namespace {

/// Kalman update with the measurement rows HP = H P (M x 6) and S = H P H^T + R, through the
/// Cholesky factor S = L L^T and W = L^-1 H P: K = W^T L^-1, so dx = W^T (L^-1 innovation) and
/// P - K H P = P - W^T W, symmetric by construction (equal to the Joseph form for this K up to
/// round-off, at a fraction of its products). Fixed sizes, closed form, no heap.
template <int M>
void applyUpdate(MekfState& s, const Eigen::Matrix<double, M, 6>& HP,
                 const Eigen::Matrix<double, M, M>& S,
                 const Eigen::Matrix<double, M, 1>& innovation) {
  Eigen::Matrix<double, M, M> L = Eigen::Matrix<double, M, M>::Zero();
  Eigen::Matrix<double, M, 1> inv_diag;
  for (int j = 0; j < M; ++j) {
    double d = S(j, j);
    for (int k = 0; k < j; ++k)
      d -= L(j, k) * L(j, k);
    L(j, j) = std::sqrt(std::max(d, 1e-300));
    inv_diag[j] = 1.0 / L(j, j);
    for (int i = j + 1; i < M; ++i) {
      double v = S(i, j);
      for (int k = 0; k < j; ++k)
        v -= L(i, k) * L(j, k);
      L(i, j) = v * inv_diag[j];
    }
  }
  // Forward substitution, one row of [H P | innovation] at a time.
  Eigen::Matrix<double, M, 6, Eigen::RowMajor> W = HP;
  Eigen::Matrix<double, M, 1> v = innovation;
  for (int i = 0; i < M; ++i) {
    for (int k = 0; k < i; ++k) {
      W.row(i) -= L(i, k) * W.row(k);
      v[i] -= L(i, k) * v[k];
    }
    W.row(i) *= inv_diag[i];
    v[i] *= inv_diag[i];
  }
  const Eigen::Matrix<double, 6, 1> dx = W.transpose() * v;
  s.q_nav_body = (s.q_nav_body * quatFromRotationVector(dx.head<3>())).normalized();
  s.bias_rad_s += dx.tail<3>();
  s.P.noalias() -= W.transpose() * W;
  s.P = 0.5 * (s.P + s.P.transpose()).eval();
}

}  // namespace

void mekfPredict(MekfState& s, const Quat& dq, double dt, double gyro_nd, double bias_rw) {
  s.q_nav_body = (s.q_nav_body * dq).normalized();
  // dtheta_k = R(omega dt)^T dtheta_{k-1} - dt * db, i.e. F = [R^T -dt I; 0 I]. With
  // P = [A B; B^T D]: F P F^T = [M1 R - dt M2, M2; M2^T, D], M1 = R^T A - dt B^T,
  // M2 = R^T B - dt D (three 3x3 products instead of two 6x6 ones).
  const Eigen::Matrix3d R = dq.toRotationMatrix();
  const Eigen::Matrix3d A = s.P.topLeftCorner<3, 3>();
  const Eigen::Matrix3d B = s.P.topRightCorner<3, 3>();
  const Eigen::Matrix3d D = s.P.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d M1 = R.transpose() * A - dt * B.transpose();
  const Eigen::Matrix3d M2 = R.transpose() * B - dt * D;
  const Eigen::Matrix3d P11 = M1 * R - dt * M2;
  s.P.topLeftCorner<3, 3>() = 0.5 * (P11 + P11.transpose());
  s.P.topRightCorner<3, 3>() = M2;
  s.P.bottomLeftCorner<3, 3>() = M2.transpose();
  s.P.bottomRightCorner<3, 3>() = 0.5 * (D + D.transpose());
  s.P.diagonal().head<3>().array() += gyro_nd * gyro_nd * dt;
  s.P.diagonal().tail<3>().array() += bias_rw * bias_rw * dt;
}

void mekfUpdateGravity(MekfState& s, const Eigen::Vector3d& acc_body, const Eigen::Vector3d& up_nav,
                       double var) {
  const Eigen::Matrix3d C = s.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d h = C.transpose() * up_nav;  // predicted up in body
  // C_true^T n = (I - [dtheta]x) C^T n = h + [h]x dtheta: H = [[h]x 0].
  const Eigen::Matrix3d Hh = skew(h);
  const Eigen::Matrix<double, 3, 6> HP = Hh * s.P.topRows<3>();
  Eigen::Matrix3d S = HP.leftCols<3>() * Hh.transpose();
  S.diagonal().array() += var;
  const Eigen::Vector3d innovation = acc_body.normalized() - h;
  applyUpdate<3>(s, HP, S, innovation);
}

namespace {

/// e and the attitude part H_a (1x3) of its Jacobian H = [H_a 0]: e = angle that rotates the
/// reference onto the measured field about up. If the estimate is rotated by eps about up
/// (C = Rz(eps) C_true) then e = eps; with C_true = C exp(dtheta), eps = -up^T C dtheta.
bool headingInnovation(const MekfState& s, const Eigen::Vector3d& mag_body,
                       const Eigen::Vector3d& mag_ref_nav, const Eigen::Vector3d& up_nav, double* e,
                       Eigen::RowVector3d* H_att) {
  const Eigen::Matrix3d C = s.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d m_nav = C * mag_body.normalized();
  const Eigen::Vector3d r_nav = mag_ref_nav.normalized();
  const Eigen::Vector3d m_h = m_nav - m_nav.dot(up_nav) * up_nav;
  const Eigen::Vector3d r_h = r_nav - r_nav.dot(up_nav) * up_nav;
  constexpr double kMinHorizontal = 0.05;  // |horizontal| of a unit field: dip < 87 deg
  if (m_h.norm() < kMinHorizontal || r_h.norm() < kMinHorizontal)
    return false;
  *e = std::atan2(r_h.cross(m_h).dot(up_nav), r_h.dot(m_h));
  *H_att = -(up_nav.transpose() * C);
  return true;
}

}  // namespace

HeadingInnovation mekfHeadingInnovation(const MekfState& s, const Eigen::Vector3d& mag_body,
                                        const Eigen::Vector3d& mag_ref_nav,
                                        const Eigen::Vector3d& up_nav) {
  HeadingInnovation hi;
  Eigen::RowVector3d H_att;
  hi.horizontal = headingInnovation(s, mag_body, mag_ref_nav, up_nav, &hi.innovation_rad, &H_att);
  if (hi.horizontal)
    hi.predicted_var = H_att * s.P.topLeftCorner<3, 3>() * H_att.transpose();
  return hi;
}

HeadingUpdate mekfUpdateHeading(MekfState& s, const Eigen::Vector3d& mag_body,
                                const Eigen::Vector3d& mag_ref_nav, const Eigen::Vector3d& up_nav,
                                double var) {
  double e = 0.0;
  Eigen::RowVector3d H_att;
  if (!headingInnovation(s, mag_body, mag_ref_nav, up_nav, &e, &H_att))
    return HeadingUpdate::kNoHorizontal;
  const Eigen::Matrix<double, 1, 6> HP = H_att * s.P.topRows<3>();
  Eigen::Matrix<double, 1, 1> S;
  S << HP.head<3>().dot(H_att) + var;
  Eigen::Matrix<double, 1, 1> innovation;
  innovation << e;  // z - h(0), with h(dtheta) = H dtheta
  applyUpdate<1>(s, HP, S, innovation);
  return HeadingUpdate::kUsed;
}

void mekfUpdateRestBias(MekfState& s, const Eigen::Vector3d& gyro_meas, double var) {
  // H = [0 I]: H P is the bias rows of P.
  const Eigen::Matrix<double, 3, 6> HP = s.P.bottomRows<3>();
  Eigen::Matrix3d S = s.P.bottomRightCorner<3, 3>();
  S.diagonal().array() += var;
  const Eigen::Vector3d innovation = gyro_meas - s.bias_rad_s;
  applyUpdate<3>(s, HP, S, innovation);
}

}  // namespace sins::ahrs
