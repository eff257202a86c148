#pragma once
// Foot-mounted ZUPT-aided inertial navigator: strapdown mechanisation of the raw IMU in a local
// level frame (z up, heading 0 at alignment) with an error-state Kalman filter on
// [dp dv dtheta dba dbg] (15 states, nav-frame attitude error: C_true = exp([dtheta]x) C).
// The zero-velocity detector (Skog et al.) decides the stance phases; there velocity is observed
// as zero (ZUPT) and, when the gyro is as quiet as its noise, the angular rate too (ZARU). The
// heading is held over straight walking by heuristic drift reduction. Vertical motion is free.
//
// It aligns at the first still window the detector finds (never on a moving sensor): tilt from
// the mean specific force (rotated with the gyro to the window's last sample, so a rolling foot
// is fine), |g| from the same still data, gyro bias from it when the gyro was at rest. Causal:
// one update per IMU sample.
#include <Eigen/Core>
#include <cstdint>

#include "core/dr/dead_reckoning.hpp"
#include "core/dr/dead_reckoning_params.hpp"
#include "core/dr/zero_velocity_detector.hpp"
#include "core/math/rotation.hpp"

namespace sins::dr {

/// When and how the navigator aligned (for the summary).
struct ZuptInsAlignment {
  bool done = false;
  double t_s = 0.0;               ///< time of the alignment (last sample of the still window)
  double window_start_t_s = 0.0;  ///< first sample of the still window
  int samples = 0;                ///< samples averaged
  /// The still window began at the first sample (the sensor was still from the start); false:
  /// motion before it was skipped.
  bool still_at_start = false;
  double skipped_s = 0.0;           ///< time from the first sample to the start of the window
  double gravity_m_s2 = 0.0;        ///< |mean specific force| over the window
  bool gyro_bias_measured = false;  ///< the gyro was at rest: its mean is the initial bias
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
};

struct ZuptInsCounters {
  std::uint64_t samples = 0;           ///< accepted samples (aligning or navigating)
  std::uint64_t rejected_samples = 0;  ///< bad input (see InputStatus)
  std::uint64_t gaps = 0;              ///< steps longer than max_step_s (not integrated)
  std::uint64_t zupt_samples = 0;      ///< zero-velocity updates
  std::uint64_t zaru_samples = 0;      ///< zero-angular-rate updates
  std::uint64_t stances = 0;           ///< stance phases (still runs after a stride)
  std::uint64_t hdr_updates = 0;       ///< heading drift reduction updates
};

using ErrorCovariance = Eigen::Matrix<double, 15, 15>;

struct ZuptInsState {
  ZuptInsAlignment alignment;
  // while aligning: the current still run
  bool have_first = false;
  double t_first_s = 0.0;
  int run_samples = 0;
  double run_start_t_s = 0.0;
  std::uint64_t run_start_sample = 0;  ///< counters.samples at the run's first sample
  Eigen::Vector3d run_acc_sum_m_s2 = Eigen::Vector3d::Zero();  ///< in the latest body frame
  Eigen::Vector3d run_gyro_sum_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d run_gyro_sum_sq_rad2_s2 = Eigen::Vector3d::Zero();  ///< per axis
  // navigation
  bool has_previous = false;
  double t_prev_s = 0.0;
  Eigen::Vector3d gyro_prev_rad_s = Eigen::Vector3d::Zero();  ///< raw, previous sample
  Eigen::Vector3d pos_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_nav_m_s = Eigen::Vector3d::Zero();
  Quat q_nav_body = Quat::Identity();
  Eigen::Vector3d acc_bias_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double gravity_m_s2 = kStandardGravity_m_s2;
  ErrorCovariance P = ErrorCovariance::Zero();
  double distance_m = 0.0;
  // stance phases (heading drift reduction)
  bool was_stationary = false;
  double moving_since_s = 0.0;
  bool have_stance_heading = false;
  double stance_heading_rad = 0.0;
  ZuptInsCounters counters;
};

class ZuptIns {
 public:
  /// Uses params.detector, params.zupt_ins and params.max_step_s.
  explicit ZuptIns(const DeadReckoningParams& params = {});

  /// One raw IMU sample (body frame, SI). The output's DR fields: acc_nav_raw/corrected hold
  /// the nav-frame acceleration (gravity removed, biases removed), zupt the stance decision.
  DeadReckoningOutput update(double t_s, const Eigen::Vector3d& acc_body_m_s2,
                             const Eigen::Vector3d& gyro_body_rad_s);
  void reset();
  /// Position, velocity and distance to zero; attitude, biases and alignment kept.
  void resetTrack();

  bool aligned() const { return state_.alignment.done; }
  const ZuptInsState& state() const { return state_; }
  const ZeroVelocityDetector& detector() const { return detector_; }
  const DeadReckoningParams& params() const { return params_; }

 private:
  InputStatus validate(double t_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro) const;
  /// Feeds the still-run accumulator; aligns when a trusted window is complete.
  void align(double t_s, double dt_s, bool stationary, const Eigen::Vector3d& acc,
             const Eigen::Vector3d& gyro);
  void finishAlignment(double t_s);
  void propagate(double dt_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro,
                 DeadReckoningOutput& out);
  template <int M>
  void correct(const Eigen::Matrix<double, M, 15>& H, const Eigen::Matrix<double, M, 1>& innovation,
               const Eigen::Matrix<double, M, M>& R);
  void headingDriftReduction(double t_s, bool stationary);

  DeadReckoningParams params_;
  ZuptInsState state_;
  ZeroVelocityDetector detector_;
};

}  // namespace sins::dr
