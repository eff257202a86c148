#pragma once
// Strapdown dead reckoning of the article (Fig. 12): per IMU sample, project the body specific
// force with the AHRS attitude C_b^n, subtract the initial specific force a_n0 (eq. 14), cancel
// the baseline shift, apply the kinematics pattern (no vertical motion, |a| limit), integrate to
// velocity and position (first order) and reset the velocity when it must be zero (ZUPT).
//
// Shape of dlaidig/vqf: Params (dead_reckoning_params.hpp), an inspectable State, update() per
// sample returning every intermediate quantity, reset().
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <limits>

#include "core/dr/baseline_estimator.hpp"
#include "core/dr/dead_reckoning_params.hpp"
#include "core/dr/zero_velocity_detector.hpp"
#include "core/math/rotation.hpp"

namespace sins::dr {

/// Bits of DeadReckoningOutput::zupt_rules: which rule(s) set the velocity to zero.
enum ZuptRule : std::uint8_t {
  kZuptNone = 0,
  kZuptAccelerationUnchanged = 1u << 0,  ///< a_n unchanged longer than acc_unchanged_duration_s
  kZuptVelocityUnchanged = 1u << 1,      ///< v_n unchanged longer than vel_unchanged_duration_s
  kZuptDetector = 1u << 2,               ///< the Skog detector says stationary
  kZuptAligning = 1u << 3,               ///< still averaging a_n0 (or waiting for it)
  kZuptCallerAtRest = 1u << 4,           ///< the caller says the body is at rest (update())
};

/// Verdict on one input sample. Rejected samples leave the state untouched (and are counted).
enum class InputStatus : std::uint8_t {
  kOk,
  kNonFinite,          ///< NaN/Inf in time, attitude, acceleration or rate
  kNotRotation,        ///< C_nav_body is not orthonormal with det +1 (tolerance 1e-3)
  kTimeNotIncreasing,  ///< t_s <= previous t_s
};
const char* inputStatusText(InputStatus status);

/// "Unchanged" run of a signal: how long it has stayed within +-threshold of its reference (the
/// run's first value or the run's mean, see UnchangedReference).
struct UnchangedRun {
  double start_t_s = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  int count = 0;
  /// If set, the first run starts at this earlier time (the signal is known to have been
  /// unchanged since then, e.g. the still window the AHRS aligned on); NaN: at its first sample.
  double first_run_start_t_s = std::numeric_limits<double>::quiet_NaN();

  /// Adds x at t_s; returns how long (s) the signal has been unchanged.
  double update(double t_s, const Eigen::Vector3d& x, double threshold,
                UnchangedReference reference);
};

struct DeadReckoningState {
  // eq. 14
  bool aligned = false;                                     ///< a_n0 known
  Eigen::Vector3d acc_nav0_m_s2 = Eigen::Vector3d::Zero();  ///< a_n0, m/s^2
  Eigen::Vector3d alignment_sum_m_s2 = Eigen::Vector3d::Zero();
  int alignment_count = 0;
  double alignment_start_t_s = 0.0;
  // integrator
  bool has_previous = false;  ///< a previous accepted sample exists
  double t_prev_s = 0.0;
  Eigen::Vector3d acc_prev_m_s2 = Eigen::Vector3d::Zero();  ///< corrected a_n of the last sample
  Eigen::Vector3d vel_nav_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_nav_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;  ///< path length of the position track, m
  Eigen::Matrix3d alignment_sum_C = Eigen::Matrix3d::Zero();  ///< sum of C_b^n while aligning
  Eigen::Vector3d alignment_sum_gyro_rad_s = Eigen::Vector3d::Zero();  ///< for the detectors
  // baseline shift
  BaselineState baseline;
  Eigen::Vector3d baseline_nav_m_s2 = Eigen::Vector3d::Zero();  ///< at the last attitude
  /// Zero-velocity samples waiting out baseline_guard_s before they update the baseline.
  struct PendingBaselineSample {
    double t_s;
    double dt_s;
    Eigen::Matrix3d C_nav_body;
    Eigen::Vector3d acc_nav_raw_m_s2;
  };
  std::deque<PendingBaselineSample> baseline_pending;
  // rules
  Eigen::Vector3d acc_smoothed_m_s2 = Eigen::Vector3d::Zero();  ///< low-passed a_n for the rule
  UnchangedRun acc_run;
  UnchangedRun vel_run;
  // counters
  std::uint64_t samples = 0;           ///< accepted samples
  std::uint64_t rejected_samples = 0;  ///< bad input (see InputStatus)
  std::uint64_t gaps = 0;              ///< steps longer than max_step_s (not integrated)
  std::uint64_t limited_samples = 0;   ///< |a_n| above max_acc_m_s2 (clipped or rejected)
  std::uint64_t zupt_samples = 0;      ///< samples with the velocity forced to zero
};

struct DeadReckoningOutput {
  double t_s = 0.0;
  InputStatus status = InputStatus::kOk;
  Eigen::Vector3d acc_nav_raw_m_s2 = Eigen::Vector3d::Zero();   ///< C_b^n a_b - a_n0 (eq. 14)
  Eigen::Vector3d baseline_nav_m_s2 = Eigen::Vector3d::Zero();  ///< baseline shift estimate
  /// Acceleration integrated: raw - baseline, vertical constraint and |a| limit applied.
  Eigen::Vector3d acc_nav_corrected_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_nav_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_nav_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;
  bool zupt = false;                ///< velocity forced to zero at this sample
  std::uint8_t zupt_rules = 0;      ///< ZuptRule bits
  bool acc_limited = false;         ///< the |a| rule clipped or rejected this sample
  bool gap = false;                 ///< step too long; not integrated
  double acc_unchanged_s = 0.0;     ///< current length of the unchanged-acceleration run, s
  double vel_unchanged_s = 0.0;     ///< current length of the unchanged-velocity run, s
  double detector_statistic = 0.0;  ///< Skog T of the current window (NaN until full)
};

class DeadReckoning {
 public:
  explicit DeadReckoning(const DeadReckoningParams& params = {});

  /// One IMU sample: time (s), attitude C_b^n from the AHRS, body specific force (m/s^2) and
  /// body angular rate (rad/s, used only by the gyro-based detectors).
  /// at_rest: the caller knows the body is at rest at this sample (a ZUPT whatever the rules).
  DeadReckoningOutput update(double t_s, const Eigen::Matrix3d& C_nav_body,
                             const Eigen::Vector3d& acc_body_m_s2,
                             const Eigen::Vector3d& gyro_body_rad_s = Eigen::Vector3d::Zero(),
                             bool at_rest = false);
  DeadReckoningOutput update(double t_s, const Quat& q_nav_body,
                             const Eigen::Vector3d& acc_body_m_s2,
                             const Eigen::Vector3d& gyro_body_rad_s = Eigen::Vector3d::Zero());

  /// Sets a_n0 of eq. 14 explicitly (e.g. from the AHRS alignment), ending any averaging.
  /// If a_n0 was measured (so it holds the accelerometer bias), pass the attitude it was measured
  /// at; zero means a_n0 is pure gravity (Earth frames). Only BaselineModel::kBodyBias uses it.
  /// The body is known to have been still since t_s (the AHRS aligned on a still window that
  /// began then): the "unchanged" rules count from t_s instead of from the first sample, so a
  /// still body gets its ZUPT from the start, not after acc_unchanged_duration_s.
  void assumeStillSince(double t_s);
  void setInitialSpecificForce(const Eigen::Vector3d& acc_nav0_m_s2,
                               const Eigen::Matrix3d& C_ref_nav_body = Eigen::Matrix3d::Zero());
  /// Back to the start: zero velocity, position and distance; a_n0 estimated again (if so set).
  void reset();

  const DeadReckoningParams& params() const { return params_; }
  const DeadReckoningState& state() const { return state_; }
  const ZeroVelocityDetector& detector() const { return detector_; }

 private:
  InputStatus validate(double t_s, const Eigen::Matrix3d& C, const Eigen::Vector3d& acc,
                       const Eigen::Vector3d& gyro) const;
  bool align(double t_s, const Eigen::Matrix3d& C_nav_body, const Eigen::Vector3d& acc_nav_m_s2,
             const Eigen::Vector3d& gyro_body_rad_s);
  void feedBaseline(double t_s, double dt, bool stationary, const Eigen::Matrix3d& C_nav_body,
                    const Eigen::Vector3d& acc_nav_raw_m_s2);
  Eigen::Vector3d limitAcceleration(const Eigen::Vector3d& acc, bool* limited) const;

  DeadReckoningParams params_;
  DeadReckoningState state_;
  ZeroVelocityDetector detector_;
};

}  // namespace sins::dr
