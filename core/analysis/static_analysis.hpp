#pragma once
// Statistics of a static capture (the IMU standing still): per-axis bias, AC RMS, noise density
// and covariance, the sample timing, and the temperature if the samples carry one. The article
// (AHRS section) sets its EKF noise from exactly this: R0 = Q0 = the square of the AC RMS of the
// gyroscopes and accelerometers.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>

#include "core/types/samples.hpp"

namespace sins::analysis {

/// Statistics of one triad (gyro in rad/s or accelerometer in m/s^2).
struct TriadStatistics {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();        ///< bias (gyro) or mean specific force
  Eigen::Vector3d std = Eigen::Vector3d::Zero();         ///< AC RMS: std about the mean
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< sample covariance, units^2
  /// One-sided white-noise density (datasheet convention), units/sqrt(Hz): std * sqrt(2 / fs),
  /// i.e. the noise power spread over 0..fs/2. The Allan white-noise coefficient N (units/sqrt(s))
  /// of the same noise is this / sqrt(2). Assumes the AC part is white.
  Eigen::Vector3d noise_density_per_sqrt_hz = Eigen::Vector3d::Zero();
};

struct TemperatureStatistics {
  bool present = false;  ///< false when no sample carries a finite temperature
  double mean_c = 0.0;
  double min_c = 0.0;
  double max_c = 0.0;
  std::size_t samples = 0;
};

struct StaticAnalysis {
  bool ok = false;
  std::string error;  ///< why not ok, in words

  std::size_t samples_used = 0;         ///< samples entering the statistics
  std::size_t rejected_non_finite = 0;  ///< samples dropped for a NaN/Inf gyro or accel value
  std::size_t timestamp_backsteps = 0;  ///< dt <= 0 (time going backwards or repeated)
  std::size_t timestamp_gaps = 0;       ///< dt > 1.5 x the median period (lost samples)
  double sample_period_s = 0.0;         ///< median time step, s
  double sample_rate_hz = 0.0;          ///< 1 / sample_period_s
  double duration_s = 0.0;              ///< last minus first timestamp, s

  TriadStatistics gyro;             ///< rad/s
  TriadStatistics acc;              ///< m/s^2
  double acc_norm_mean_m_s2 = 0.0;  ///< |mean specific force| (local gravity when level or not)
  TemperatureStatistics temperature;

  /// The article's EKF noise: R0 = Q0 = diag(AC RMS^2). Per-sample variances at sample_rate_hz.
  Eigen::Vector3d r0_gyro_rad2_s2() const { return gyro.std.cwiseAbs2(); }
  Eigen::Vector3d r0_acc_m2_s4() const { return acc.std.cwiseAbs2(); }
};

/// Analyses a static capture. Needs at least 10 usable samples with increasing timestamps on the
/// whole; samples with NaN/Inf gyro or accel values are dropped and counted.
StaticAnalysis analyzeStatic(std::span<const ImuSample> samples);

}  // namespace sins::analysis
