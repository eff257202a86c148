#pragma once
// Magnetometer-to-IMU alignment from still poses of one capture.
//
// At rest the accelerometer measures gravity, and the angle between gravity and the Earth's
// field (90 deg - dip) is the same in every pose. With g_i the down direction (-acc) in the body
// frame and m_i the calibrated field in the magnetometer's axes, the rotation R (body <- sensor)
// makes g_i . R m_i = sin(dip) for every i. Linear first step: g_i' M m_i - c = 0 is linear in
// the 9 entries of M and c; its null vector gives M = s R_0 (scaled to the nearest rotation;
// the sign is chosen so that det > 0: both chips are right-handed, and R and -R fit equally).
// Then Gauss-Newton on the angle residual asin(g_i . R m_i) - dip over a small rotation and the
// dip, whose covariance gives the 1-sigma values. R splits into the nearest signed permutation
// (the wiring, axis_map.hpp) and a small rotation (the mounting).
//
// The 1-sigma values treat the poses as independent; consecutive samples of one pose are not,
// so read them as a lower bound.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>

namespace sins::calib {

struct MagAlignmentParams {
  /// Poses whose |acc| is within this fraction of the median |acc| count as still (gravity only).
  double still_tolerance = 0.02;
  std::size_t min_poses = 50;
  /// The given axis map is called wrong when its residual exceeds this multiple of the best
  /// residual (which is the measured noise of the two sensors together) ...
  double wrong_map_ratio = 3.0;
  /// ... and this floor, deg (a perfect simulation has almost no residual).
  double wrong_map_floor_deg = 1.0;
  /// Two chips on one board are a few degrees apart once the axis map is applied; a larger
  /// remainder means the still poses (or the calibration) do not determine the rotation.
  double max_alignment_deg = 10.0;
};

struct MagAlignmentResult {
  bool ok = false;
  std::string error;
  std::size_t poses_used = 0;
  Eigen::Matrix3d rotation_body_sensor = Eigen::Matrix3d::Identity();  ///< R, the whole estimate
  Eigen::Matrix3d axis_map_body_sensor = Eigen::Matrix3d::Identity();  ///< nearest to R
  Eigen::Matrix3d alignment_body = Eigen::Matrix3d::Identity();        ///< R = alignment * axis_map
  double alignment_angle_deg = 0.0;                                    ///< angle of alignment_body
  Eigen::Vector3d alignment_sigma_deg = Eigen::Vector3d::Zero();  ///< 1-sigma about body x, y, z
  double dip_deg = 0.0;
  double dip_sigma_deg = 0.0;
  double residual_deg = 0.0;        ///< RMS angle residual with R
  double given_residual_deg = 0.0;  ///< RMS angle residual with the given axis map alone
  bool given_map_fits = true;       ///< false: the given axis map is wrong (see message)
  std::string message;              ///< one sentence for people
};

/// mag_sensor_uT: calibrated field in the magnetometer's axes (W (m - b)); acc_body: specific
/// force in the body frame, paired one to one; given_axis_map: the board description to check.
MagAlignmentResult estimateMagAlignment(std::span<const Eigen::Vector3d> mag_sensor_uT,
                                        std::span<const Eigen::Vector3d> acc_body,
                                        const Eigen::Matrix3d& given_axis_map,
                                        const MagAlignmentParams& params = {});

}  // namespace sins::calib
