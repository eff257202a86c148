#pragma once
// Per-sample output and diagnostics of the AHRS (same fields for every mode, so that the seed
// filter and the MEKF can be compared side by side).
#include <Eigen/Core>
#include <cstdint>

#include "core/ahrs/ahrs_params.hpp"
#include "core/math/rotation.hpp"

namespace sins::ahrs {

/// What a gate decided about one sensor in one cycle.
enum class GateDecision : std::uint8_t {
  kUsed,          ///< the sample went into the filter
  kNoSample,      ///< no new sample this cycle (magnetometer slower than the IMU)
  kNotAligned,    ///< still in the initial alignment
  kDisabled,      ///< sensor switched off (6-D mode, or no magnetometer during alignment)
  kRejectedNorm,  ///< | |a| - g | or | |m| - |m_n0| | outside its tolerance
  kRejectedDip,   ///< dip angle differs from its reference by more than the tolerance
  /// Back inside tolerance, but not yet for the hold-off time (accelerometer: acc_holdoff_s;
  /// magnetometer: mag_min_undisturbed_s).
  kHoldOff,
  kRejectedBadInput,    ///< NaN/Inf, or a zero vector
  kStale,               ///< magnetometer sample too old at the next IMU step
  kRejectedInnovation,  ///< mekf: heading disagrees with the gyro-propagated heading
  kUnusedNoAcc,         ///< seed: magnetometer valid, but unused while the accelerometer is not
  /// Accelerometer: the caller reported the body accelerating (the pipeline, while the dead
  /// reckoning is between stops on a level platform), so gravity was not observed this cycle.
  kSuspendedMotion,
  kNoHorizontal,  ///< mekf: magnetometer valid, but the field is (nearly) vertical: no heading
};

const char* toString(GateDecision decision);

/// Running counters, for gate statistics and bad-input reporting.
struct AhrsCounters {
  std::uint64_t imu_samples = 0;
  std::uint64_t mag_samples = 0;
  std::uint64_t imu_bad_input = 0;  ///< NaN/Inf or non-increasing time: sample skipped
  std::uint64_t imu_gaps = 0;       ///< steps longer than max_imu_gap_s (not integrated)
  std::uint64_t acc_used = 0;
  std::uint64_t acc_rejected = 0;   ///< norm or hold-off
  std::uint64_t acc_suspended = 0;  ///< not used: the caller reported motion (kSuspendedMotion)
  std::uint64_t mag_used = 0;
  std::uint64_t mag_rejected_norm = 0;
  std::uint64_t mag_rejected_dip = 0;
  std::uint64_t mag_holdoff = 0;
  std::uint64_t mag_rejected_innovation = 0;  ///< heading disagrees with the gyro (mekf)
  std::uint64_t mag_no_horizontal = 0;        ///< used nowhere: field nearly vertical (mekf)
  std::uint64_t mag_new_reference = 0;        ///< a consistent new field became the reference
  std::uint64_t mag_after_max_rejection = 0;  ///< used with inflated variance after long rejection
  std::uint64_t mag_unused_no_acc = 0;
  std::uint64_t mag_bad_input = 0;
  std::uint64_t mag_stale = 0;
  std::uint64_t rest_samples = 0;
  std::uint64_t rest_bias_rejected = 0;  ///< rest samples kept out of the bias (innovation test)
};

struct AhrsOutput {
  double t_s = 0.0;
  AhrsMode mode = AhrsMode::kMekf;
  NavFrame frame = NavFrame::kEnu;
  bool aligned = false;                ///< false during the initial alignment (attitude = identity)
  bool aligned_at_rest = false;        ///< false if alignment timed out without a static window
  bool input_ok = true;                ///< false: this IMU sample was rejected (see input_error)
  const char* input_error = "";        ///< static text, empty when input_ok
  Quat q_nav_body = Quat::Identity();  ///< Hamilton, body -> nav
  Eigen::Matrix3d C_nav_body = Eigen::Matrix3d::Identity();    ///< C_b^n (the article's Fig. 14)
  EulerZyx euler;                                              ///< roll/pitch/yaw of C_b^n, rad
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();  ///< filtered angular rate
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();   ///< gyro-bias estimate
  /// Diagonal of P: seed [omega(3) q(4)], mekf [attitude error(3) rad^2, bias(3) (rad/s)^2, 0].
  Eigen::Matrix<double, 7, 1> p_diag = Eigen::Matrix<double, 7, 1>::Zero();
  int p_size = 0;  ///< 7 (seed) or 6 (mekf)
  GateDecision acc_gate = GateDecision::kNotAligned;
  GateDecision mag_gate = GateDecision::kNotAligned;
  bool acc_used = false;
  bool mag_used = false;
  bool at_rest = false;      ///< runtime rest detector (both modes report it; mekf uses it)
  int gn_iterations = 0;     ///< seed: Gauss-Newton iterations this cycle (0 if not run)
  double gn_residual = 0.0;  ///< seed: eq. 8 cost f(q) at the solution (unit vectors)
  bool gn_converged = false;
};

}  // namespace sins::ahrs
