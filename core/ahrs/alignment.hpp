#pragma once
// Initial alignment window: accumulates a static period at start and gives the article's
// a_n0, m_n0, the gyro bias and the AC RMS noise levels (R0 = Q0).
#include <Eigen/Core>

#include "core/ahrs/ahrs_params.hpp"

namespace sins::ahrs {

struct AlignmentWindow {
  bool started = false;
  double t_start_s = 0.0;
  double t_last_s = 0.0;
  int n_imu = 0;
  Eigen::Vector3d sum_gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_gyro_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_acc = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_acc_sq = Eigen::Vector3d::Zero();
  int n_mag = 0;
  Eigen::Vector3d sum_mag = Eigen::Vector3d::Zero();

  void reset() { *this = AlignmentWindow{}; }
  void addImu(double t_s, const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc);
  void addMag(const Eigen::Vector3d& mag);
  double duration_s() const { return started ? t_last_s - t_start_s : 0.0; }

  Eigen::Vector3d meanGyro() const { return sum_gyro / n_imu; }
  Eigen::Vector3d meanAcc() const { return sum_acc / n_imu; }
  Eigen::Vector3d meanMag() const { return sum_mag / n_mag; }
  /// Per-axis AC RMS (standard deviation about the mean).
  Eigen::Vector3d gyroAcRms() const;
  Eigen::Vector3d accAcRms() const;
  /// Rest test of the whole window (see AhrsParams::rest_*_threshold).
  bool isStatic(const AhrsParams& p) const;
};

}  // namespace sins::ahrs
