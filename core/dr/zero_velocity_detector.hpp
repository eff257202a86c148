#pragma once
// Sliding-window zero-velocity detectors (Skog et al. 2010) on body-frame IMU data. Causal: the
// decision for a sample uses that sample and the W - 1 before it.
#include <Eigen/Core>
#include <vector>

#include "core/dr/dead_reckoning_params.hpp"

namespace sins::dr {

class ZeroVelocityDetector {
 public:
  explicit ZeroVelocityDetector(const DetectorParams& params = {});

  /// Adds one sample; returns true if the window is full and the statistic is below threshold.
  bool update(const Eigen::Vector3d& acc_body_m_s2, const Eigen::Vector3d& gyro_body_rad_s);
  void reset();
  /// g used by MAG and SHOE from now on, m/s^2 (the DR sets |a_n0| when params say <= 0).
  void setGravity(double gravity_m_s2) { gravity_m_s2_ = gravity_m_s2; }
  /// Gyro bias subtracted before ARE and SHOE, rad/s.
  void setGyroBias(const Eigen::Vector3d& bias_rad_s) { gyro_bias_rad_s_ = bias_rad_s; }

  /// Test statistic T of the last full window (NaN until the window is full).
  double statistic() const { return statistic_; }
  bool windowFull() const { return count_ >= window_; }
  const DetectorParams& params() const { return params_; }

 private:
  double computeStatistic() const;

  DetectorParams params_;
  int window_ = 1;
  std::vector<Eigen::Vector3d> acc_;
  std::vector<Eigen::Vector3d> gyro_;
  int next_ = 0;
  int count_ = 0;
  double statistic_;
  double gravity_m_s2_;
  Eigen::Vector3d gyro_bias_rad_s_ = Eigen::Vector3d::Zero();
};

}  // namespace sins::dr
