#include "core/calib/mag_alignment.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/calib/axis_map.hpp"
#include "core/types/samples.hpp"

namespace sins::calib {
namespace {

struct Pose {
  Eigen::Vector3d down_body;  ///< unit, -acc
  Eigen::Vector3d m_sensor;   ///< unit, calibrated field
};

double elevation(const Pose& p, const Eigen::Matrix3d& R) {
  return std::asin(std::clamp(p.down_body.dot(R * p.m_sensor), -1.0, 1.0));
}

/// RMS of the angle residual about its mean (the dip) for rotation R.
double rmsResidual(const std::vector<Pose>& poses, const Eigen::Matrix3d& R, double* dip) {
  double sum = 0.0;
  for (const Pose& p : poses) {
    sum += elevation(p, R);
  }
  *dip = sum / static_cast<double>(poses.size());
  double ss = 0.0;
  for (const Pose& p : poses) {
    ss += (elevation(p, R) - *dip) * (elevation(p, R) - *dip);
  }
  return std::sqrt(ss / static_cast<double>(poses.size()));
}

// Null vector of [vec(g m') , -1]: M (row-major in x[0..8]) and c = x[9].
Eigen::Matrix3d linearEstimate(const std::vector<Pose>& poses) {
  Eigen::Matrix<double, 10, 10> N = Eigen::Matrix<double, 10, 10>::Zero();
  for (const Pose& p : poses) {
    Eigen::Matrix<double, 10, 1> row;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        row(3 * j + k) = p.down_body(j) * p.m_sensor(k);
      }
    }
    row(9) = -1.0;
    N.noalias() += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 10, 10>> eig(N);
  const Eigen::Matrix<double, 10, 1> x = eig.eigenvectors().col(0);
  Eigen::Matrix3d M;
  M << x(0), x(1), x(2), x(3), x(4), x(5), x(6), x(7), x(8);
  if (M.determinant() < 0.0) {
    M = -M;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

std::string text(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[400];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

}  // namespace

MagAlignmentResult estimateMagAlignment(std::span<const Eigen::Vector3d> mag_sensor_uT,
                                        std::span<const Eigen::Vector3d> acc_body,
                                        const Eigen::Matrix3d& given_axis_map,
                                        const MagAlignmentParams& params) {
  MagAlignmentResult r;
  if (mag_sensor_uT.size() != acc_body.size()) {
    r.error = "the magnetometer and accelerometer samples must be paired one to one";
    return r;
  }
  std::vector<double> acc_norms;
  for (const auto& a : acc_body) {
    if (a.allFinite()) {
      acc_norms.push_back(a.norm());
    }
  }
  if (acc_norms.empty()) {
    r.error = "no accelerometer samples";
    return r;
  }
  std::nth_element(acc_norms.begin(), acc_norms.begin() + acc_norms.size() / 2, acc_norms.end());
  const double g = acc_norms[acc_norms.size() / 2];
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < acc_body.size(); ++i) {
    const double a = acc_body[i].norm();
    const double m = mag_sensor_uT[i].norm();
    if (std::isfinite(a) && std::isfinite(m) && m > 0.0 &&
        std::abs(a - g) <= params.still_tolerance * g) {
      poses.push_back({-acc_body[i] / a, mag_sensor_uT[i] / m});
    }
  }
  r.poses_used = poses.size();
  if (poses.size() < params.min_poses) {
    r.error = text(
        "only %.0f still samples (|acc| within %.0f %% of g): at least %.0f are needed to "
        "measure the magnetometer-to-IMU alignment",
        static_cast<double>(poses.size()), 100.0 * params.still_tolerance,
        static_cast<double>(params.min_poses));
    return r;
  }

  // Gauss-Newton on x = [small rotation (3), dip] from the linear estimate.
  Eigen::Matrix3d R = linearEstimate(poses);
  double dip = 0.0;
  rmsResidual(poses, R, &dip);
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  double sse = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    H.setZero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    sse = 0.0;
    for (const Pose& p : poses) {
      const Eigen::Vector3d v = R * p.m_sensor;
      const double s = std::clamp(p.down_body.dot(v), -1.0 + 1e-12, 1.0 - 1e-12);
      const double e = std::asin(s) - dip;
      Eigen::Vector4d J;
      J << v.cross(p.down_body) / std::sqrt(1.0 - s * s), -1.0;
      H.noalias() += J * J.transpose();
      rhs -= J * e;
      sse += e * e;
    }
    const Eigen::Vector4d dx = H.ldlt().solve(rhs);
    const Eigen::Vector3d theta = dx.head<3>();
    if (theta.norm() > 0.0) {
      R = Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix() * R;
    }
    dip += dx(3);
    if (dx.norm() < 1e-12) {
      break;
    }
  }
  const double n = static_cast<double>(poses.size());
  const Eigen::Matrix4d cov = (sse / (n - 4.0)) * H.ldlt().solve(Eigen::Matrix4d::Identity());
  r.rotation_body_sensor = R;
  r.residual_deg = rmsResidual(poses, R, &dip) * kRadToDeg;
  r.dip_deg = dip * kRadToDeg;
  r.dip_sigma_deg = std::sqrt(std::max(0.0, cov(3, 3))) * kRadToDeg;
  r.alignment_sigma_deg = cov.diagonal().head<3>().cwiseMax(0.0).cwiseSqrt() * kRadToDeg;
  double given_dip = 0.0;
  r.given_residual_deg = rmsResidual(poses, given_axis_map, &given_dip) * kRadToDeg;

  const auto nearest = nearestSignedPermutation(R);
  if (!nearest) {
    r.error = text(
        "the rotation between the magnetometer and the IMU is not close to any axis "
        "permutation (residual %.2f deg); check the axis map by hand",
        r.residual_deg);
    return r;
  }
  r.axis_map_body_sensor = *nearest;
  r.alignment_body = R * nearest->transpose();
  r.alignment_angle_deg = Eigen::AngleAxisd(r.alignment_body).angle() * kRadToDeg;
  if (r.alignment_angle_deg > params.max_alignment_deg) {
    r.error = text(
        "the rotation left after the nearest axis map (%.1f deg) is more than the %.0f deg two "
        "chips on one board are apart, and the residual drops only from %.2f to %.2f deg RMS: "
        "the still poses do not determine it (calibrate first, then hold the board still in "
        "more orientations)",
        r.alignment_angle_deg, params.max_alignment_deg, r.given_residual_deg, r.residual_deg);
    return r;
  }
  r.ok = true;
  r.given_map_fits = *nearest == given_axis_map ||
                     r.given_residual_deg <= std::max(params.wrong_map_ratio * r.residual_deg,
                                                      params.wrong_map_floor_deg);
  if (r.given_map_fits) {
    r.message = "axis map " + axisMapText(given_axis_map) + " fits; " +
                text("alignment %.2f deg (1-sigma %.3f, %.3f, %.3f deg about body x, y, z), ",
                     r.alignment_angle_deg, r.alignment_sigma_deg.x(), r.alignment_sigma_deg.y(),
                     r.alignment_sigma_deg.z()) +
                text(
                    "dip %.2f +- %.3f deg, residual %.2f deg RMS (%.2f deg without the "
                    "alignment) over ",
                    r.dip_deg, r.dip_sigma_deg, r.residual_deg, r.given_residual_deg) +
                text("%.0f still samples", n);
  } else {
    r.message = "axis map " + axisMapText(given_axis_map) +
                text(
                    " does not fit: the angle between gravity and the field varies by %.2f deg "
                    "RMS with it, %.2f deg with ",
                    r.given_residual_deg, r.residual_deg) +
                axisMapText(*nearest) +
                text(" (plus %.2f deg alignment); the magnetometer's axes are wired as ",
                     r.alignment_angle_deg) +
                axisMapText(*nearest) + ": set that axis map";
  }
  return r;
}

}  // namespace sins::calib
