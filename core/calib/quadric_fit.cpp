#include "core/calib/quadric_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace sins::calib {
namespace {

using Mat99 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

bool kept(std::span<const std::uint8_t> keep, std::size_t i) {
  return keep.empty() || keep[i];
}

// Columns of the model's design matrix as combinations of the full quadric's 9 columns
// [x^2 y^2 z^2 2xy 2xz 2yz 2x 2y 2z] (d = -1 moves the constant to the right-hand side).
Eigen::MatrixXd modelBasis(MagModel model) {
  switch (model) {
    case MagModel::kOffsetOnly: {  // a (x^2+y^2+z^2) + 2p x + 2q y + 2r z = 1
      Eigen::MatrixXd T = Eigen::MatrixXd::Zero(9, 4);
      T(0, 0) = T(1, 0) = T(2, 0) = 1.0;
      T(6, 1) = T(7, 2) = T(8, 3) = 1.0;
      return T;
    }
    case MagModel::kDiagonal: {  // a x^2 + b y^2 + c z^2 + 2p x + 2q y + 2r z = 1
      Eigen::MatrixXd T = Eigen::MatrixXd::Zero(9, 6);
      T(0, 0) = T(1, 1) = T(2, 2) = 1.0;
      T(6, 3) = T(7, 4) = T(8, 5) = 1.0;
      return T;
    }
    case MagModel::kAuto:
    case MagModel::kFull:
      break;
  }
  return Eigen::MatrixXd::Identity(9, 9);
}

Eigen::Matrix3d quadricMatrix(const Vec9& s) {
  Eigen::Matrix3d M;
  M << s(0), s(3), s(4), s(3), s(1), s(5), s(4), s(5), s(2);
  return M;
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

Conditioning computeConditioning(std::span<const Eigen::Vector3d> points_uT,
                                 std::span<const std::uint8_t> keep) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points_uT.size(); ++i) {
    if (kept(keep, i)) {
      sum += points_uT[i];
      ++n;
    }
  }
  Conditioning c;
  if (n == 0) {
    return c;
  }
  c.centre_uT = sum / static_cast<double>(n);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < points_uT.size(); ++i) {
    if (kept(keep, i)) {
      sum_sq += (points_uT[i] - c.centre_uT).squaredNorm();
    }
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(n));
  c.scale_uT = rms > 0.0 ? rms : 1.0;
  return c;
}

namespace {

// phi of conditioned points, a block at a time, so that S += Phi Phi' runs as one small
// matrix product (SIMD) instead of 55 scalar updates per point; no full design matrix.
template <typename Select>
void accumulateBlocks(std::span<const Eigen::Vector3d> points_uT, const Conditioning& conditioning,
                      double sign, Select select, QuadricNormals* normals) {
  constexpr Eigen::Index kBlock = 256;
  Eigen::Matrix<double, 10, kBlock> phi;
  const double inv_scale = 1.0 / conditioning.scale_uT;
  Eigen::Index filled = 0;
  auto flush = [&] {
    if (filled > 0) {
      normals->S.noalias() += sign * (phi.leftCols(filled) * phi.leftCols(filled).transpose());
      filled = 0;
    }
  };
  for (std::size_t i = 0; i < points_uT.size(); ++i) {
    if (!select(i)) {
      continue;
    }
    const Eigen::Vector3d x = (points_uT[i] - conditioning.centre_uT) * inv_scale;
    phi.col(filled) << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), 2.0 * x.x() * x.y(),
        2.0 * x.x() * x.z(), 2.0 * x.y() * x.z(), 2.0 * x.x(), 2.0 * x.y(), 2.0 * x.z(), 1.0;
    ++filled;
    if (sign > 0.0) {
      ++normals->count;
    } else {
      --normals->count;
    }
    if (filled == kBlock) {
      flush();
    }
  }
  flush();
}

}  // namespace

QuadricNormals accumulateQuadricNormals(std::span<const Eigen::Vector3d> points_uT,
                                        const Conditioning& conditioning,
                                        std::span<const std::uint8_t> keep) {
  QuadricNormals normals;
  accumulateBlocks(
      points_uT, conditioning, 1.0, [&](std::size_t i) { return kept(keep, i); }, &normals);
  return normals;
}

QuadricNormals removeRejectedPoints(const QuadricNormals& all_normals,
                                    std::span<const Eigen::Vector3d> points_uT,
                                    const Conditioning& conditioning,
                                    std::span<const std::uint8_t> keep) {
  QuadricNormals normals = all_normals;
  accumulateBlocks(
      points_uT, conditioning, -1.0, [&](std::size_t i) { return !keep[i]; }, &normals);
  return normals;
}

QuadricFit solveQuadric(const QuadricNormals& normals, const Conditioning& conditioning,
                        MagModel model, double reference_field_uT) {
  QuadricFit fit;
  const Eigen::MatrixXd T = modelBasis(model);
  const auto k = static_cast<std::size_t>(T.cols());
  const char* name = magModelName(model == MagModel::kAuto ? MagModel::kFull : model);
  if (normals.count <= k) {
    fit.error = std::string("too few points for the ") + name + " model";
    return fit;
  }
  const Mat99 S99 = normals.S.topLeftCorner<9, 9>();
  const Vec9 s9 = normals.S.block<9, 1>(0, 9);
  const Eigen::MatrixXd A = T.transpose() * S99 * T;
  const Eigen::VectorXd rhs = T.transpose() * s9;

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_a(A, Eigen::EigenvaluesOnly);
  const double lmin = eig_a.eigenvalues().minCoeff();
  const double lmax = eig_a.eigenvalues().maxCoeff();
  fit.condition_number = lmin > 0.0 ? lmax / lmin : std::numeric_limits<double>::infinity();
  if (!(lmin > 0.0) || fit.condition_number > 1e13) {
    fit.error = std::string("the points do not determine the ") + name +
                " model (its normal matrix is singular); rotate the sensor through more "
                "orientations";
    return fit;
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  const Eigen::VectorXd u = ldlt.solve(rhs);
  const Vec9 sigma = T * u;

  // Algebraic residual variance and parameter covariance, for the offset's 1-sigma.
  const double n = static_cast<double>(normals.count);
  const double sse = std::max(0.0, sigma.dot(S99 * sigma) - 2.0 * sigma.dot(s9) + n);
  const double var = sse / (n - static_cast<double>(k));
  const Eigen::MatrixXd cov_u = var * ldlt.solve(Eigen::MatrixXd::Identity(k, k));
  const Mat99 cov_sigma = T * cov_u * T.transpose();

  // Shape: the quadric matrix must be definite, otherwise this is no ellipsoid.
  const Eigen::Matrix3d M = quadricMatrix(sigma);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig_m(M);
  const Eigen::Vector3d lam = eig_m.eigenvalues();
  const double tol = 1e-12 * lam.cwiseAbs().maxCoeff();
  const int positive = (lam.array() > tol).count();
  const int negative = (lam.array() < -tol).count();
  if (positive != 3 && negative != 3) {
    const bool hyperboloid = positive > 0 && negative > 0 && positive + negative == 3;
    fit.error = std::string(
                    "the points do not lie on an ellipsoid: the best-fitting quadric "
                    "of the ") +
                name + " model is " +
                (hyperboloid ? "a hyperboloid" : "degenerate (a cylinder or paraboloid)") +
                format(" (eigenvalues %.3g, %.3g, %.3g)", lam(0), lam(1), lam(2)) +
                "; rotate the sensor through more orientations, remove magnetic disturbances, "
                "or choose a lower-order model";
    return fit;
  }
  const Eigen::Vector3d n_vec = sigma.segment<3>(6);
  const Eigen::Vector3d xc =
      -eig_m.eigenvectors() * (eig_m.eigenvalues().cwiseInverse().asDiagonal() *
                               (eig_m.eigenvectors().transpose() * n_vec));
  const double kk = 1.0 + xc.dot(M * xc);  // (x - xc)' M (x - xc) = kk
  const Eigen::Matrix3d E = M / kk;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig_e(
      E / (conditioning.scale_uT * conditioning.scale_uT));
  const Eigen::Vector3d mu = eig_e.eigenvalues();  // 1 / semi-axis^2, 1/uT^2
  if (!(mu.minCoeff() > 0.0) || !std::isfinite(mu.maxCoeff())) {
    fit.error = std::string("the best-fitting quadric of the ") + name +
                " model is an imaginary ellipsoid (no real points); the data are not a sphere "
                "of measurements";
    return fit;
  }
  const Eigen::Vector3d radii_uT = mu.cwiseSqrt().cwiseInverse();
  const double field_uT =
      reference_field_uT > 0.0 ? reference_field_uT : std::cbrt(radii_uT.prod());
  Eigen::Matrix3d W = field_uT * eig_e.eigenvectors() * mu.cwiseSqrt().asDiagonal() *
                      eig_e.eigenvectors().transpose();
  W = 0.5 * (W + W.transpose()).eval();
  if (model == MagModel::kOffsetOnly && reference_field_uT <= 0.0) {
    W.setIdentity();  // exact: a sphere needs no soft-iron correction
  }

  // d xc = -M^-1 (dM xc + dn) for each of the 9 coefficients.
  Eigen::Matrix<double, 3, 9> J;
  const Eigen::Matrix3d M_inv = eig_m.eigenvectors() *
                                eig_m.eigenvalues().cwiseInverse().asDiagonal() *
                                eig_m.eigenvectors().transpose();
  const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix3d dM = Eigen::Matrix3d::Zero();
    dM(pairs[j][0], pairs[j][1]) = dM(pairs[j][1], pairs[j][0]) = 1.0;
    J.col(j) = -M_inv * (dM * xc);
  }
  for (int j = 0; j < 3; ++j) {
    J.col(6 + j) = -M_inv.col(j);
  }
  const Eigen::Matrix3d cov_b =
      conditioning.scale_uT * conditioning.scale_uT * J * cov_sigma * J.transpose();

  fit.ok = true;
  fit.calibration.soft_iron_W = W;
  fit.calibration.hard_iron_uT = conditioning.centre_uT + conditioning.scale_uT * xc;
  fit.calibration.field_uT = field_uT;
  fit.calibration.model = model;
  fit.hard_iron_sigma_uT = cov_b.diagonal().cwiseMax(0.0).cwiseSqrt();
  return fit;
}

}  // namespace sins::calib
