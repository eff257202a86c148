#include "core/ahrs/seed_ekf.hpp"

#include <cmath>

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

/// In-place lower Cholesky factor of the SPD N x N matrix L (S = L L^T, upper part unused);
/// returns the reciprocal diagonal, or false if S is not positive definite.
template <int N>
bool choleskyLower(Eigen::Matrix<double, N, N>& L, Eigen::Matrix<double, N, 1>& inv_diag) {
  for (int j = 0; j < N; ++j) {
    double d = L(j, j);
    for (int k = 0; k < j; ++k)
      d -= L(j, k) * L(j, k);
    if (!(d > 0.0))
      return false;
    d = std::sqrt(d);
    L(j, j) = d;
    inv_diag[j] = 1.0 / d;
    for (int i = j + 1; i < N; ++i) {
      double s = L(i, j);
      for (int k = 0; k < j; ++k)
        s -= L(i, k) * L(j, k);
      L(i, j) = s * inv_diag[j];
    }
  }
  return true;
}

/// Solves L Y = B in place (forward substitution), one row of the right-hand side at a time so
/// each step is a short vector operation over all its columns.
template <int N, int Cols>
void forwardSubstitute(
    const Eigen::Matrix<double, N, N>& L, const Eigen::Matrix<double, N, 1>& inv_diag,
    Eigen::Matrix<double, N, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>& b) {
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<double, 1, Cols> row = b.row(i);
    for (int k = 0; k < i; ++k)
      row -= L(i, k) * b.row(k);
    b.row(i) = row * inv_diag[i];
  }
}

/// Kalman update observing the first N state components directly (H = [I_N 0]): with
/// S = H P H^T + R = L L^T (one Cholesky factorisation) and W = L^-1 H P, the gain is
/// K = P H^T S^-1 = W^T L^-1, so x += W^T (L^-1 innovation) and eq. 4's P - K H P = P - W^T W,
/// applied as N symmetric rank-one downdates (P stays exactly symmetric). No K, no inverse, no
/// heap. Returns false (state unchanged) if S is not positive definite.
template <int N>
bool directObservationUpdate(SeedEkfState& s, const Eigen::Matrix<double, N, 1>& innovation) {
  Eigen::Matrix<double, N, N> L = s.P.template topLeftCorner<N, N>();
  L.diagonal() += s.r_diag.template head<N>();
  Eigen::Matrix<double, N, 1> inv_diag;
  if (!choleskyLower<N>(L, inv_diag))
    return false;
  Eigen::Matrix<double, N, 7, Eigen::RowMajor> W = s.P.template topRows<N>();
  forwardSubstitute<N, 7>(L, inv_diag, W);
  Eigen::Matrix<double, N, 1> v = innovation;
  forwardSubstitute<N, 1>(L, inv_diag, v);
  s.x.noalias() += W.transpose() * v;
  for (int k = 0; k < N; ++k)
    s.P.noalias() -= W.row(k).transpose() * W.row(k);
  return true;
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
  // (A P A^T) = (A P) A^T: the left block columns are those of A P; of the right ones only the
  // lower block is computed, the upper one is the transpose of the lower-left (symmetry).
  Matrix7d P;
  P.leftCols<3>() = AP.leftCols<3>();
  P.bottomRightCorner<4, 4>().noalias() = AP.bottomLeftCorner<4, 3>() * B.transpose();
  P.bottomRightCorner<4, 4>().noalias() += AP.bottomRightCorner<4, 4>() * D.transpose();
  P.topRightCorner<3, 4>() = P.bottomLeftCorner<4, 3>().transpose();
  P.diagonal() += s.q_diag;
  s.P = P;
  symmetrise(s.P);
}

void seedUpdate(SeedEkfState& s, const Eigen::Vector3d& omega_meas, const Quat* q_obs) {
  if (q_obs != nullptr) {
    // H = I7: z = [omega q].
    Vector7d innovation;
    innovation.head<3>() = omega_meas - s.x.head<3>();
    innovation.tail<4>() = quatToWxyz(*q_obs) - s.x.tail<4>();
    directObservationUpdate<7>(s, innovation);
  } else {
    // H = [I3 0]: only the rate is observed.
    directObservationUpdate<3>(s, Eigen::Vector3d(omega_meas - s.x.head<3>()));
  }
  normaliseQuat(s.x);
}

}  // namespace sins::ahrs
