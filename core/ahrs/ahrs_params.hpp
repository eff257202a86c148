#pragma once
// Parameters of the attitude and heading reference system (AHRS). Every field documents its unit
// and why the default was chosen; the defaults are tuned for real MEMS sensors (ADIS16470-class
// gyro, RM3100-class magnetometer, 100 Hz .. 2 kHz), not for the simulator.
#include "core/types/samples.hpp"

namespace sins::ahrs {

/// Which estimator runs inside the AHRS.
enum class AhrsMode {
  kSeed,  ///< the article's 7-state EKF x = [omega q] with a Gauss-Newton quaternion observation
  kMekf,  ///< multiplicative (error-state) EKF on attitude error + gyro bias (default)
};

/// Navigation frame of the output q_nav_body.
enum class NavFrame {
  kInitialBody,  ///< the article's frame: the body frame at the end of the initial alignment
  kEnu,          ///< x east, y north (magnetic north rotated by the declination), z up
  kNed,          ///< x north, y east, z down
};

const char* toString(AhrsMode mode);
const char* toString(NavFrame frame);

struct AhrsParams {
  AhrsMode mode = AhrsMode::kMekf;
  NavFrame frame = NavFrame::kEnu;
  /// Magnetic declination, rad, east positive: true north = magnetic north rotated by -decl about
  /// up. 0 means heading is referenced to magnetic north.
  double declination_rad = 0.0;
  /// false gives the inclination-only (6-D) filter: the magnetometer is ignored, heading comes
  /// from the gyro only and starts at yaw 0 in Earth frames.
  bool use_magnetometer = true;

  // --- initial alignment (static period at start, the article's a_n0, m_n0, R0 = Q0) ---
  double alignment_duration_s = 2.0;  ///< length of the static window, s
  /// If no static window is found within this time, align on the last window anyway with zero
  /// gyro bias (flagged in the output), s.
  double alignment_timeout_s = 10.0;
  /// A window is static when the RMS deviation of |gyro| stays below this and |mean gyro| is below
  /// it too (no MEMS gyro has a larger bias after factory calibration), rad/s. 2 deg/s as vqf.
  double rest_gyro_threshold_rad_s = 2.0 * kDegToRad;
  /// ... and the RMS deviation of the accelerometer below this, m/s^2 (0.5 as vqf).
  double rest_acc_threshold_m_s2 = 0.5;

  // --- runtime rest detection (mekf: fast gyro-bias learning while still) ---
  double rest_min_duration_s = 1.5;  ///< rest must last this long before it is declared, s
  double rest_filter_tau_s = 0.5;    ///< low-pass time constant of the rest detector, s

  // --- loose-coupling gates (the article's Fig. 6 plus a dip-angle test and hold-off) ---
  bool gates_enabled = true;  ///< false uses every accelerometer and magnetometer sample
  /// Accelerometer used only when | |a| - g | is below this, m/s^2 (0.1 g: allows hand-held motion
  /// while rejecting hard accelerations, whose direction error would be up to ~6 deg).
  double acc_norm_tolerance_m_s2 = 0.1 * kStandardGravity_m_s2;
  // Magnetic disturbances (mag_disturbance.hpp): norm and dip against a reference that adapts.
  /// The field is disturbed when its norm differs from the reference by more than this, uT
  /// (about 10 % of the Earth's field; vqf's magNormTh). A calibration leaves ~1 % of ripple.
  double mag_norm_tolerance_uT = 5.0;
  /// ... or its dip angle (between up and the field) by more than this, rad (vqf: 10 deg; 5 deg
  /// was better on BROAD and the simulator).
  double dip_tolerance_rad = 5.0 * kDegToRad;
  /// mekf: ... or its heading disagrees with the gyro-propagated heading by more than
  /// max(this, 3 sigma of the predicted heading), rad: catches a disturbance that keeps |m| and
  /// the dip (a magnet carried with the sensor). The field is used again once it agrees with the
  /// gyro. 0 (default) disables the test: on the 12 BROAD recordings it raised the mean error
  /// from 2.03 to 2.17 deg (indoor fields bend by more than 5 deg along a path, and an
  /// inclination error e shows as e * tan(dip) of heading), so it suits clean outdoor fields.
  double mag_innovation_tolerance_rad = 0.0;
  /// ... not tested after this long without a heading update (the gyro heading itself may have
  /// drifted by more than the tolerance), s.
  double mag_innovation_timeout_s = 20.0;
  /// Low-pass of the norm and dip before the tests, s (single-sample noise is not a disturbance).
  double mag_current_tau_s = 0.05;
  /// Time the field must stay inside the tolerance before it is used again, s.
  double mag_min_undisturbed_s = 0.5;
  /// Time constant with which the reference follows an undisturbed field, s.
  double mag_ref_tau_s = 20.0;
  /// A field that differs from the reference but stays consistent for this long while the body
  /// rotates becomes the new reference, s (a new room; a magnet on the case is not consistent
  /// under rotation, so it is never accepted).
  double mag_new_field_s = 20.0;
  /// ... counting only the time the body turns faster than this, rad/s.
  double mag_new_field_min_rate_rad_s = 20.0 * kDegToRad;
  /// After this long rejected, the magnetometer is used again with its variance multiplied by
  /// mag_rejection_factor (a bounded time without heading updates), s.
  double mag_max_rejection_s = 60.0;
  /// Variance factor after mag_max_rejection_s; also the rate at which the rejection budget
  /// refills while the field is undisturbed.
  double mag_rejection_factor = 2.0;
  double acc_holdoff_s = 0.1;  ///< accelerometer gate reopens after this long inside tolerance, s
  /// A magnetometer sample older than this at the next IMU step is dropped, s.
  double mag_max_age_s = 0.1;
  /// An IMU gap longer than this is not integrated (the step is counted as a gap), s.
  double max_imu_gap_s = 0.5;

  // --- seed: Gauss-Newton on eq. 8 ---
  int gn_max_iterations = 10;      ///< iteration cap
  double gn_tolerance_rad = 1e-9;  ///< converged when the rotation step is below this, rad

  // --- seed: noise (R0 = Q0 from the alignment's AC RMS, with floors for ideal sensors) ---
  double seed_gyro_noise_floor_rad_s = 1e-4;  ///< lower bound on the gyro AC RMS, rad/s
  double seed_acc_noise_floor_m_s2 = 1e-3;    ///< lower bound on the accelerometer AC RMS, m/s^2
  double seed_initial_p = 1e-4;  ///< initial P diagonal (the article: "a relatively small value")
  /// The constant-rate model's error: the largest angular acceleration expected, rad/s^2 (its
  /// Q per step is (this * T)^2, so the state's rate follows the gyro within a sample).
  double seed_angular_acc_rad_s2 = 100.0;

  // --- mekf: noise densities (set the filter's time constants: tau = density / gyro density) ---
  /// Gyro angle random walk used by the filter, rad/s/sqrt(Hz). Deliberately larger than the
  /// ADIS16470 datasheet (0.008 deg/s/sqrt(Hz)) to cover scale-factor and misalignment errors.
  double gyro_noise_density_rad_s_rthz = 0.3 * kDegToRad;
  /// Gyro bias random walk, rad/s^2/sqrt(Hz) (i.e. rad/s per sqrt(s)).
  double gyro_bias_random_walk_rad_s2_rthz = 1e-4;
  /// Gravity-direction noise density of the low-passed accelerometer, rad*sqrt(s): the filter
  /// follows the low-pass with time constant this / gyro density (1.3 s; the low-pass itself
  /// averages the motion over acc_lowpass_tau_s). Chosen on the BROAD recordings: 0.2-0.9 deg
  /// changed their mean inclination error by 0.04 deg only.
  double acc_direction_noise_rad_rts = 0.1 * kDegToRad;
  /// Time constant of the low-pass that the accelerometer passes, in the gyro-propagated frame,
  /// before the mekf observes gravity (see gravity_lowpass.hpp), s. 0 observes raw samples.
  double acc_lowpass_tau_s = 3.0;
  /// Extra accelerometer noise while moving: the variance is multiplied by 1 + (dev / scale)^2
  /// with dev = | |a| - g |, m/s^2.
  double acc_dynamic_scale_m_s2 = 0.3;
  /// Heading noise density of the magnetometer, rad*sqrt(s): heading time constant = this / gyro
  /// density (18 s with the defaults; vqf's tauMag is 9 s). Indoor fields bend by degrees from
  /// place to place; the gyro holds heading better than that over tens of seconds.
  double mag_heading_noise_rad_rts = 5.4 * kDegToRad;
  /// Gyro white noise at rest for the bias pseudo-measurement, rad/s/sqrt(Hz).
  double rest_gyro_noise_density_rad_s_rthz = 0.05 * kDegToRad;
  /// A rest sample is used for the bias only if |gyro - bias| is within this many sigma (sample
  /// noise and bias uncertainty): the rest detector's low-pass lags a motion onset, and the first
  /// samples of a turn taken as "bias" moved it by 0.12 deg/s on the simulated tumble (seed 2). 0
  /// disables the test.
  double rest_bias_gate_sigma = 3.0;
  /// Attitude uncertainty after a static alignment, rad (x10 after an alignment timeout).
  double mekf_initial_tilt_std_rad = 1.0 * kDegToRad;
  double mekf_initial_heading_std_rad = 3.0 * kDegToRad;
  double mekf_initial_bias_std_rad_s = 0.2 * kDegToRad;    ///< after a static alignment, rad/s
  double mekf_unaligned_bias_std_rad_s = 1.0 * kDegToRad;  ///< after the alignment timeout, rad/s

  /// Every field equal (a live parameter change needs a new Ahrs only if this is false).
  bool operator==(const AhrsParams&) const = default;
};

}  // namespace sins::ahrs
