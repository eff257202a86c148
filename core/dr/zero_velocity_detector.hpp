#pragma once
// Sliding-window zero-velocity detectors (Skog et al. 2010; MBGTD of pyshoe) on body-frame IMU
// data. Causal: the decision for a sample uses that sample and the W - 1 before it. T is in units
// of the sensor's noise: the sigmas are given or measured on the first still run (NoiseSource).
#include <Eigen/Core>
#include <vector>

#include "core/dr/dead_reckoning_params.hpp"

namespace sins::dr {

/// White noise measured over a run of stationary samples from the differences of consecutive
/// samples (sigma^2 = mean (x_k - x_{k-1})^2 / 2 per axis, RMS over the three axes): a slow
/// sway of a standing person or a drifting bias does not count as noise.
class StillRunNoise {
 public:
  void add(const Eigen::Vector3d& acc_body_m_s2, const Eigen::Vector3d& gyro_body_rad_s);
  void clear() { count_ = 0; }
  int count() const { return count_; }
  double accSigma() const { return sigma(acc_sum_sq_); }
  double gyroSigma() const { return sigma(gyro_sum_sq_); }

 private:
  double sigma(const Eigen::Vector3d& diff_sum_sq) const;

  int count_ = 0;
  Eigen::Vector3d acc_prev_, gyro_prev_;
  Eigen::Vector3d acc_sum_sq_, gyro_sum_sq_;  ///< sums of squared differences
};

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
  /// ARE statistic of the current window whatever the type: mean ||w - bias||^2 / sigma_w^2
  /// (about 3 for a sensor at rest; NaN until the window is full).
  double angularRateEnergy() const;
  bool windowFull() const { return count_ >= window_; }
  const DetectorParams& params() const { return params_; }
  /// Noise sigmas T is normalised with now (given, or measured: see NoiseSource).
  double sigmaAcc() const { return sigma_acc_m_s2_; }
  double sigmaGyro() const { return sigma_gyro_rad_s_; }
  /// Still runs the noise was measured on so far (0: the sigmas are still the given ones).
  int noiseMeasurements() const { return noise_measurements_; }

 private:
  double computeStatistic(DetectorType type) const;
  double mbgtdDistance() const;
  void measureNoise(bool stationary, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro);

  DetectorParams params_;
  int window_ = 1;
  std::vector<Eigen::Vector3d> acc_;
  std::vector<Eigen::Vector3d> gyro_;
  int next_ = 0;
  int count_ = 0;
  double statistic_;
  double gravity_m_s2_;
  Eigen::Vector3d gyro_bias_rad_s_ = Eigen::Vector3d::Zero();
  double sigma_acc_m_s2_;
  double sigma_gyro_rad_s_;
  StillRunNoise still_run_;
  int noise_measurements_ = 0;
  // MBGTD scratch (sized once): samples in time order and the distance prefix sums.
  mutable std::vector<Eigen::Vector3d> ordered_acc_;
  mutable std::vector<double> distance_prefix_;
};

}  // namespace sins::dr
