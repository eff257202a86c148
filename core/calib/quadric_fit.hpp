#pragma once
// Least-squares quadric fit (seed article eq. 1-2) on conditioned points, one pass over the data.
//
//   a x^2 + b y^2 + c z^2 + 2f xy + 2g xz + 2h yz + 2p x + 2q y + 2r z + d = 0      (eq. 1)
//
// Conditioning: x = (m_raw - centre) / scale with centre = mean and scale = RMS distance from it,
// so every column of the design matrix is O(1).
// Constraint: d = -1. Eq. 2 (min sigma' B'B sigma) needs one; after centring on the mean the
// origin lies inside the convex hull of points on an ellipsoid, hence strictly inside the
// ellipsoid, so Q(0) = d != 0 for every ellipsoid we can meet and d = -1 loses none. It turns the
// problem into an ordinary linear least-squares solve (LDLT of the normal matrix), whose
// covariance gives the 1-sigma of the hard-iron offset directly.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>

#include "core/calib/mag_calibration.hpp"

namespace sins::calib {

/// x = (m_raw - centre_uT) / scale_uT.
struct Conditioning {
  Eigen::Vector3d centre_uT = Eigen::Vector3d::Zero();
  double scale_uT = 1.0;
};

/// Sum of phi phi^T over points, phi = [x^2 y^2 z^2 2xy 2xz 2yz 2x 2y 2z 1] (conditioned).
struct QuadricNormals {
  Eigen::Matrix<double, 10, 10> S = Eigen::Matrix<double, 10, 10>::Zero();
  std::size_t count = 0;
};

/// keep: empty (use all) or one flag per point (nonzero = use).
Conditioning computeConditioning(std::span<const Eigen::Vector3d> points_uT,
                                 std::span<const std::uint8_t> keep = {});
QuadricNormals accumulateQuadricNormals(std::span<const Eigen::Vector3d> points_uT,
                                        const Conditioning& conditioning,
                                        std::span<const std::uint8_t> keep = {});

/// all_normals (accumulated over every point) minus the points whose keep flag is 0: costs
/// O(rejected points), which makes each outlier-rejection refit nearly free.
QuadricNormals removeRejectedPoints(const QuadricNormals& all_normals,
                                    std::span<const Eigen::Vector3d> points_uT,
                                    const Conditioning& conditioning,
                                    std::span<const std::uint8_t> keep);

struct QuadricFit {
  bool ok = false;
  std::string error;
  MagCalibration calibration;  ///< W, b, field (model set)
  Eigen::Vector3d hard_iron_sigma_uT = Eigen::Vector3d::Zero();
  double condition_number = 0.0;  ///< of the model's conditioned normal matrix
};

/// Solves one model (not kAuto) from the accumulated normals and recovers the ellipsoid.
/// reference_field_uT <= 0 scales W to det(W) = 1 (field = geometric-mean radius).
QuadricFit solveQuadric(const QuadricNormals& normals, const Conditioning& conditioning,
                        MagModel model, double reference_field_uT);

}  // namespace sins::calib
