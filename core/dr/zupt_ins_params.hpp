#pragma once
// Parameters of the foot-mounted ZUPT-aided inertial navigator (zupt_ins.hpp): an error-state
// Kalman filter on position, velocity, attitude and both sensor biases (Foxlin 2005; the OpenShoe
// and pyshoe filters), with zero-velocity and zero-angular-rate updates and heuristic heading
// drift reduction (Borenstein et al. 2009). Noise figures are densities, so the filter does not
// depend on the sample rate.
#include "core/types/samples.hpp"

namespace sins::dr {

struct ZuptInsParams {
  // --- process noise: the strapdown model between stance phases -------------------------------
  /// Accelerometer white noise (velocity random walk), m/s^2/sqrt(Hz). Inflated above a MEMS
  /// datasheet's value (~1e-3): a shoe's impacts and vibration are not in the model.
  double acc_noise_m_s2_rt_hz = 0.035;
  /// Gyro white noise (angle random walk), rad/s/sqrt(Hz); inflated in the same way.
  double gyro_noise_rad_s_rt_hz = 0.035 * kDegToRad;
  double acc_bias_random_walk_m_s3_rt_hz = 1e-4;     ///< accelerometer bias instability
  double gyro_bias_random_walk_rad_s2_rt_hz = 1e-5;  ///< gyro bias instability

  // --- initial uncertainty (after the alignment) ----------------------------------------------
  double initial_tilt_sigma_rad = 1.0 * kDegToRad;
  double initial_acc_bias_sigma_m_s2 = 0.05;
  double initial_gyro_bias_sigma_rad_s = 0.5 * kDegToRad;

  // --- alignment at the first still window -----------------------------------------------------
  /// A still run (detector says stationary) shorter than this is not trusted for alignment, s.
  double alignment_min_duration_s = 0.05;
  /// The alignment ends at the end of the first trusted still run or after this long, s.
  double alignment_max_duration_s = 0.5;

  // --- measurements while stationary -----------------------------------------------------------
  /// ZUPT: velocity observed as zero with this 1-sigma, m/s.
  double zupt_velocity_sigma_m_s = 0.01;
  /// ZARU: while stationary and the window's angular-rate energy (in units of the measured gyro
  /// noise, ~3 at rest) is below this, the rate is observed as zero (noise: the measured gyro
  /// sigma), which estimates the gyro bias. A stance phase (the foot rolls) stays above it.
  bool zero_rate_update = true;
  double zero_rate_max_energy = 25.0;

  // --- heuristic drift reduction (heading) -----------------------------------------------------
  /// At the start of each stance, if the heading differs from the previous stance's by less
  /// than hdr_max_heading_change_rad (a straight walk), the previous heading is observed with
  /// noise hdr_heading_sigma_rad: gyro drift cannot turn a straight walk, real turns pass.
  bool heading_drift_reduction = true;
  /// Walking curves too: a loop turns a few degrees per stride, so only nearly equal headings
  /// count as straight, and the observation is weak (gyro drift is a fraction of a degree per
  /// stride).
  double hdr_max_heading_change_rad = 2.0 * kDegToRad;
  double hdr_heading_sigma_rad = 3.0 * kDegToRad;
  /// Motion shorter than this between two still runs does not start a new stance (detector
  /// flicker inside one stance), s.
  double hdr_min_stride_s = 0.2;
};

}  // namespace sins::dr
