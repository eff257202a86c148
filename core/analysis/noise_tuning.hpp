#pragma once
// Noise figures of one IMU, measured from a static capture, in the form a fusion filter loads
// them (`fuse --profile FILE`). Written and read as a small `key = value` text file:
//
//   # comments start with '#'; blank lines are ignored
//   format = sins-noise-tuning 1
//   gyro_noise_density_rad_s_sqrt_hz = 1.39e-4
//   gyro_bias_rad_s = 1e-3 -2e-3 5e-4          (vectors: three numbers, x y z)
//   gyro_rate_random_walk_rad_s_sqrt_s = none  (not measured: record too short)
//
// Every key is required exactly once; unknown keys, NaN/Inf and malformed numbers are errors
// with their line number.
//
// Conventions (both are given so nobody has to guess a sqrt(2)):
//  * noise density: one-sided PSD^(1/2), the datasheet convention (ADIS16470: 0.008
//  deg/s/sqrt(Hz)).
//    White noise of density D sampled at fs has a per-sample std of D * sqrt(fs / 2).
//  * random walk coefficient (ARW, VRW): the Allan deviation at tau = 1 s, N = D / sqrt(2)
//    (ADIS16470: 0.34 deg/sqrt(h)). Per-sample std at fs: N * sqrt(fs). Continuous-time
//    process noise spectral density: N^2.
//  * bias instability: the IEEE B = Allan floor / 0.664. Datasheets (ADIS16470: 8 deg/h, 13 ug)
//    and the simulator's DeviceConfig quote the floor itself as "in-run bias stability", i.e.
//    0.664 * B here.
#include <Eigen/Core>
#include <string>
#include <string_view>

namespace sins::analysis {

struct NoiseTuning {
  // --- where the figures come from
  double sample_rate_hz = 0.0;  ///< rate of the analysed capture, Hz (the variances hold at it)
  double duration_s = 0.0;      ///< length of the capture, s

  // --- gyroscope (scalars are the RMS over the three axes)
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  ///< static mean: turn-on bias
  /// AC RMS^2 per sample at sample_rate_hz: the article's EKF R0 = Q0 for the rate part.
  Eigen::Vector3d gyro_variance_rad2_s2 = Eigen::Vector3d::Zero();
  double gyro_noise_density_rad_s_sqrt_hz = 0.0;  ///< white rate noise, one-sided density
  double gyro_arw_rad_sqrt_s = 0.0;               ///< angle random walk N (Allan, tau = 1 s)
  double gyro_bias_instability_rad_s = 0.0;       ///< B = Allan minimum / 0.664
  double gyro_bias_instability_tau_s = 0.0;       ///< tau of that minimum, s
  /// K (Allan slope +1/2 at tau = 3 s), rad/s/sqrt(s); NaN when the record is too short.
  double gyro_rate_random_walk_rad_s_sqrt_s = 0.0;
  /// Process noise of a random-walk gyro-bias state, rad/s/sqrt(s): K when measured, otherwise
  /// B / sqrt(tau_B) (the bias drifts by about B over tau_B; a heuristic, stated as such).
  double gyro_bias_walk_rad_s_sqrt_s = 0.0;

  // --- accelerometer (scalars are the RMS over the three axes)
  Eigen::Vector3d acc_mean_m_s2 = Eigen::Vector3d::Zero();  ///< static mean specific force
  /// AC RMS^2 per sample at sample_rate_hz: the article's EKF R0 = Q0 for the accelerometers.
  Eigen::Vector3d acc_variance_m2_s4 = Eigen::Vector3d::Zero();
  double acc_noise_density_m_s2_sqrt_hz = 0.0;  ///< white acceleration noise, one-sided density
  double acc_vrw_m_s_sqrt_s = 0.0;              ///< velocity random walk N (Allan, tau = 1 s)
  double acc_bias_instability_m_s2 = 0.0;       ///< B = Allan minimum / 0.664
  double acc_bias_instability_tau_s = 0.0;      ///< tau of that minimum, s
  /// Acceleration random walk K, m/s^2/sqrt(s); NaN when the record is too short.
  double acc_random_walk_m_s2_sqrt_s = 0.0;
  /// Process noise of a random-walk accel-bias state, m/s^2/sqrt(s) (as for the gyro).
  double acc_bias_walk_m_s2_sqrt_s = 0.0;
};

/// The file text for `tuning`, with a comment line per key (numbers round-trip exactly).
std::string formatNoiseTuning(const NoiseTuning& tuning);

struct NoiseTuningParse {
  bool ok = false;
  std::string error;   ///< "line 7: ..." when not ok
  int error_line = 0;  ///< 1-based line of the error, 0 when not tied to a line
  NoiseTuning tuning;
};

NoiseTuningParse parseNoiseTuning(std::string_view text);

/// Reads a tuning file (written by the apps through io::writeFileAtomically).
NoiseTuningParse loadNoiseTuning(const std::string& path);

}  // namespace sins::analysis
