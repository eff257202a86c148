#pragma once
// Parameters of the dead-reckoning filter (article "Dead Reckoning (DR) Using ADIS16470",
// eq. 14, the kinematics pattern, ZUPT and baseline-shift cancellation), plus the standard
// zero-velocity detectors of Skog et al. (2010). Every rule is a named field with its unit and the
// article's value as default: the defaults are the article's method (its plain nav-frame baseline
// offset); the "lab floor" profile (profile.hpp) adds the body-bias baseline model.
#include <cstdint>

#include "core/dr/zupt_ins_params.hpp"
#include "core/types/samples.hpp"

namespace sins::dr {

/// Numerical integration of acceleration to velocity and velocity to position.
enum class Integration : std::uint8_t {
  /// First order (trapezoidal, the article's "method 2"):
  /// v_i = v_{i-1} + (a_{i-1} + a_i)/2 * dt, p_i = p_{i-1} + (v_{i-1} + v_i)/2 * dt.
  /// The article prints v_i = v_{i-1} + a_{i-1} t + (a_i - a_{i-1})/2, dropping dt in the last
  /// term; this is the dimensionally correct form.
  kTrapezoidal,
  /// Zeroth-order hold (the article's "method 1"): v_i = v_{i-1} + a_{i-1} dt,
  /// p_i = p_{i-1} + v_{i-1} dt. Kept to reproduce the comparison of its Fig. 7.
  kZeroOrderHold,
};

/// What to do with a navigation-frame acceleration whose magnitude exceeds max_acc_m_s2.
enum class AccLimitMode : std::uint8_t {
  kOff,     ///< no limit
  kClip,    ///< scale the vector down to max_acc_m_s2 (keeps its direction)
  kReject,  ///< treat the sample as noise: use zero acceleration for it
};

/// Where a_n0 of eq. 14 (the specific force subtracted after projection) comes from.
enum class InitialSpecificForce : std::uint8_t {
  /// Average C_b^n a_b over the first alignment_duration_s of data (the article: the navigation
  /// frame is the initial body frame and a_n0 holds gravity and the initial bias together).
  kEstimateAtStart,
  /// Earth-referenced AHRS with an ENU navigation frame: a_n0 = (0, 0, +g).
  kEarthEnu,
  /// Earth-referenced AHRS with an NED navigation frame: a_n0 = (0, 0, -g).
  kEarthNed,
  /// Wait for DeadReckoning::setInitialSpecificForce (e.g. from the AHRS alignment); until then
  /// samples are consumed without integrating.
  kExternal,
};

/// How the baseline shift of a_n is modelled.
enum class BaselineModel : std::uint8_t {
  /// The article: one slowly moving offset of a_n, an exponentially forgotten average of a_n
  /// over zero-velocity periods (baseline_forgetting_per_s).
  kNavOffset,
  /// A body-frame accelerometer bias b plus a nav-frame offset d (attitude error x g), estimated
  /// by a small Kalman filter from zero-velocity periods: a_n = (C_b^n - C_ref) b + d, where
  /// C_ref is the attitude while a_n0 was averaged (0 if a_n0 is pure gravity). Unlike a plain
  /// offset it follows the chair's turns at once, since the bias turns with the body.
  kBodyBias,
};

/// What "unchanged" is measured against in the kinematic rules.
enum class UnchangedReference : std::uint8_t {
  kRunStart,  ///< the value when the run began: a slow drift ends the run after 1 threshold
  kRunMean,   ///< the run's mean so far: tolerates twice the drift (the mean follows it)
};

/// Which zero-velocity decision drives ZUPT.
enum class ZuptMode : std::uint8_t {
  kOff,              ///< never reset the velocity (pure integration)
  kKinematicRules,   ///< the article's rules (acceleration / velocity unchanged too long)
  kDetector,         ///< a Skog et al. detector on the body-frame IMU data
  kRulesOrDetector,  ///< either of the two
};

/// Zero-velocity detectors of I. Skog, P. Handel, J.-O. Nilsson, J. Rantakokko, "Zero-velocity
/// detection - an algorithm evaluation", IEEE Trans. Biomed. Eng. 57(11), 2010, and the MBGTD of
/// B. Wagstaff, V. Peretroukhin, J. Kelly (IPIN 2017, utiasSTARS/pyshoe). Each computes a test
/// statistic T over a window of W body-frame samples, in units of the sensor's noise; the sample
/// is stationary if T < gamma. pyshoe's names: SHOE = kGlrtShoe, ARED = kAngularRateEnergy,
/// AMVD = kAccMovingVariance, MBGTD = kMbgtd.
enum class DetectorType : std::uint8_t {
  /// MV / AMVD: T = 1/(sigma_a^2 W) sum ||a_k - mean(a)||^2
  kAccMovingVariance,
  /// MAG: T = 1/(sigma_a^2 W) sum (||a_k|| - g)^2
  kAccMagnitude,
  /// ARE / ARED: T = 1/(sigma_w^2 W) sum ||w_k||^2
  kAngularRateEnergy,
  /// GLRT / SHOE: T = 1/W sum [ ||a_k - g mean(a)/||mean(a)|| ||^2 / sigma_a^2
  ///                           + ||w_k||^2 / sigma_w^2 ]
  kGlrtShoe,
  /// MBGTD: T = D^2 / sigma_a^2, D the largest mean distance ||a_p - a_q|| between the samples
  /// before a split of the window (p <= i) and after a later one (q >= j), over all i < j.
  kMbgtd,
};

/// Where the noise sigmas that normalise T come from.
enum class NoiseSource : std::uint8_t {
  kGiven,  ///< sigma_acc_m_s2 and sigma_gyro_rad_s as set
  /// Those values until the detector has said "stationary" for noise_window_samples in a row;
  /// then the white noise measured over that still run (from consecutive differences, so a slow
  /// sway is not noise; RMS over the axes).
  kFirstStillWindow,
};

struct DetectorParams {
  DetectorType type = DetectorType::kGlrtShoe;
  int window_samples = 20;          ///< W, samples (100 ms at 200 Hz)
  double sigma_acc_m_s2 = 0.01;     ///< accelerometer noise std used to normalise T, m/s^2
  double sigma_gyro_rad_s = 0.002;  ///< gyro noise std used to normalise T, rad/s
  double threshold = 2.0e3;         ///< gamma, dimensionless; stationary if T < gamma
  /// g in MAG and SHOE, m/s^2; <= 0: |a_n0|, the specific force measured while aligning, which
  /// carries the accelerometer's bias and scale error (a 3 mg bias alone is T = 4.6 at 0.014).
  double gravity_m_s2 = 0.0;
  /// Subtract the mean gyro rate of the alignment period (turn-on bias) before ARE and SHOE.
  bool remove_gyro_bias = true;
  NoiseSource noise_source = NoiseSource::kGiven;
  /// Length of the still run the noise is measured on (kFirstStillWindow), samples.
  int noise_window_samples = 400;
  /// Adaptive: measure the noise again on every later still run of noise_window_samples and
  /// follow it (each new measurement weighs noise_adapt_weight), so T stays in units of the
  /// sensor's present noise (temperature, vibration of the floor). Needs kFirstStillWindow.
  bool adaptive_noise = false;
  double noise_adapt_weight = 0.2;  ///< weight of a new still-run measurement, (0, 1]
};

/// Which navigator turns the IMU samples into a track.
enum class Navigator : std::uint8_t {
  /// The article's dead reckoning (dead_reckoning.hpp) on the AHRS attitude: the chair and
  /// cart profiles.
  kArticle,
  /// The foot-mounted ZUPT-aided INS (zupt_ins.hpp) on the raw IMU, with its own attitude.
  kZuptIns,
};

struct DeadReckoningParams {
  Navigator navigator = Navigator::kArticle;
  /// kZuptIns only (it also uses detector and max_step_s; the article's rules do not apply).
  ZuptInsParams zupt_ins;

  // --- eq. 14: a_n = C_b^n a_b - a_n0 -----------------------------------------------------------
  InitialSpecificForce initial_specific_force = InitialSpecificForce::kEstimateAtStart;
  /// Length of the static period at start averaged into a_n0 (kEstimateAtStart), seconds.
  double alignment_duration_s = 1.0;

  // --- integration ------------------------------------------------------------------------------
  Integration integration = Integration::kTrapezoidal;
  /// Steps longer than this (gaps in the stream) are not integrated, seconds.
  double max_step_s = 0.2;

  // --- kinematics pattern of the article's swivel chair ----------------------------------------
  /// "No z-axis moving in the navigation frame": force a_z, v_z and p_z to 0 (DR only).
  bool constrain_vertical = true;
  /// "The acceleration cannot be larger than +-1 m/s^2" (magnitude of the corrected a_n), m/s^2.
  double max_acc_m_s2 = 1.0;
  AccLimitMode acc_limit_mode = AccLimitMode::kClip;

  // --- ZUPT --------------------------------------------------------------------------------------
  ZuptMode zupt_mode = ZuptMode::kKinematicRules;
  /// "Acceleration cannot remain unchanged for more than 500 ms if the system is moving":
  /// if |a_n - mean of the current run| stays below the threshold for longer than the duration,
  /// the velocity is reset to zero (and held there while it stays so). <= 0 disables the rule.
  double acc_unchanged_duration_s = 0.5;
  double acc_unchanged_threshold_m_s2 = 0.02;  ///< "unchanged" band for a_n, m/s^2
  /// Time constant of a first-order low-pass on a_n before the "unchanged" test, s (0: raw a_n).
  /// Not in the article: sample noise (ADIS16470 ~0.014 m/s^2 at 200 Hz) would otherwise break
  /// every run; 50 ms cuts it 5x for 50 ms more ZUPT latency.
  double acc_unchanged_smoothing_s = 0.05;
  UnchangedReference unchanged_reference = UnchangedReference::kRunStart;
  /// "Velocity cannot stay unchanged for longer than 2 s": if v_n stays within the threshold of
  /// its run's mean for longer than this, it is reset to zero once (and a new run starts).
  /// <= 0 disables the rule.
  double vel_unchanged_duration_s = 2.0;
  double vel_unchanged_threshold_m_s = 0.01;  ///< "unchanged" band for v_n, m/s
  DetectorParams detector;

  // --- baseline-shift cancellation ---------------------------------------------------------------
  /// Estimate the slowly moving offset of a_n during zero-velocity periods and subtract it.
  bool baseline_cancellation = true;
  /// Forgetting factor of the baseline estimate per second of zero-velocity data: the weight an
  /// old estimate keeps after 1 s of stationary samples (per sample: factor^dt). In (0, 1).
  double baseline_forgetting_per_s = 0.3;
  BaselineModel baseline_model = BaselineModel::kNavOffset;
  /// kBodyBias: initial 1-sigma of the body bias and of the nav offset, m/s^2.
  double baseline_initial_sigma_m_s2 = 0.1;
  /// kBodyBias: random walk of the body bias (bias instability), m/s^2/sqrt(s).
  double baseline_bias_random_walk_m_s2_rt_s = 1e-4;
  /// kBodyBias: random walk of the nav offset (attitude error drift), m/s^2/sqrt(s).
  double baseline_offset_random_walk_m_s2_rt_s = 2e-3;
  /// kBodyBias: white noise of one a_n sample at rest, m/s^2 (ADIS16470: 100 ug/rtHz at 200 Hz).
  double baseline_sample_noise_m_s2 = 0.014;
  /// The last samples of a zero-velocity period may already be motion (every detector lags), so
  /// samples enter the baseline only once the ZUPT has lasted this much longer, s.
  double baseline_guard_s = 0.1;
};

}  // namespace sins::dr
