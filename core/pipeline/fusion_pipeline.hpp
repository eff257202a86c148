#pragma once
// The one per-sample pipeline that both the headless app and the GUI worker run:
//   raw magnetometer -> calibration (m_cal = W (m_raw - b)) -> AHRS magnetometer queue,
//   IMU -> AHRS cycle -> dead reckoning with the AHRS attitude C_b^n.
//
// The dead-reckoning frame is the AHRS frame. a_n0 of eq. 14 comes from the AHRS alignment:
// |a| measured at rest along the AHRS's "up" (the initial body frame: the mean accelerometer
// direction; ENU/NED: +z/-z), with the alignment attitude as the bias model's reference. So the
// DR stays inactive until the AHRS is aligned, then starts at zero position and velocity.
// The DR gets the gyro rate minus the AHRS bias estimate (its detectors want a bias-free rate);
// the AHRS gets the accelerometer minus the DR's kinematic acceleration while moving (see
// compensate_acceleration).
//
// Plain C++ (core), no Qt; no exceptions for bad input: bad samples are counted and skipped.
#include <cstdint>
#include <optional>

#include "core/ahrs/ahrs.hpp"
#include "core/calib/mag_calibration.hpp"
#include "core/dr/dead_reckoning.hpp"
#include "core/types/samples.hpp"

namespace sins::pipeline {

struct PipelineParams {
  ahrs::AhrsParams ahrs;  ///< mode seed|mekf, frame initial|enu|ned, gates, noise...
  /// Dead-reckoning rules, detector, baseline. initial_specific_force is ignored: a_n0 always
  /// comes from the AHRS alignment (see the file comment).
  dr::DeadReckoningParams dr;
  /// Applied to every raw magnetometer sample; none: samples are used as they come.
  std::optional<calib::MagCalibration> mag_calibration;
  /// false (--no-gates): accept every accelerometer and magnetometer sample (overrides
  /// ahrs.gates_enabled).
  bool gates_enabled = true;
  /// While the dead reckoning says the body moves (no ZUPT), the AHRS gets the accelerometer
  /// minus the DR's kinematic acceleration of the previous sample (C_b^n^T a_n, corrected), so a
  /// push does not tilt its gravity reference (the |a| gate cannot see a horizontal 0.8 m/s^2:
  /// | |a| - g | is only 0.03 m/s^2, yet the direction is off by 4.7 deg). At rest nothing is
  /// subtracted. false: the AHRS sees the raw accelerometer. mekf only: the seed filter's
  /// Gauss-Newton observation follows each accelerometer sample almost fully, which makes this
  /// loop unstable (11.9 deg RMS on the chair circle), so the seed always gets the raw one.
  bool compensate_acceleration = true;
};

/// One pipeline step, one per IMU sample (values only, copyable).
struct FusionSample {
  double t_s = 0.0;
  ahrs::AhrsOutput ahrs;       ///< q_nav_body, C_nav_body, euler, bias, gates...
  dr::DeadReckoningOutput dr;  ///< acc_nav raw/corrected, baseline, vel, pos, zupt...
  bool dr_active = false;      ///< false until the AHRS is aligned (dr then holds zeros)
};

struct PipelineCounters {
  std::uint64_t imu_samples = 0;        ///< IMU samples given to processImu
  std::uint64_t mag_samples = 0;        ///< magnetometer samples given to processMag
  std::uint64_t imu_rejected = 0;       ///< rejected by the AHRS (NaN/Inf, time not increasing)
  std::uint64_t mag_rejected = 0;       ///< NaN/Inf or zero (raw or after calibration)
  std::uint64_t dr_samples = 0;         ///< samples integrated by the dead reckoning
  std::uint64_t dr_rejected = 0;        ///< rejected by the dead reckoning (see its InputStatus)
  std::uint64_t zupt_samples = 0;       ///< samples with the velocity forced to zero
  std::uint64_t reinitialisations = 0;  ///< reinitialise() calls and frame-changing setParams
  std::uint64_t track_resets = 0;       ///< resetTrack() calls
};

class FusionPipeline {
 public:
  explicit FusionPipeline(const PipelineParams& params = {});

  /// AHRS cycle, then (once aligned) dead reckoning with the AHRS attitude.
  FusionSample processImu(const ImuSample& imu);
  /// Calibration applied, then queued in the AHRS (used at the next IMU step at or after t_s).
  void processMag(const MagSample& raw_mag);

  /// Live change. What resets:
  /// - any AHRS field (or gates_enabled) changed: like reinitialise() (new alignment, possibly a
  ///   new frame, track from zero): the Ahrs cannot take new parameters with its state kept;
  /// - only DR params changed: the track restarts at zero in the same frame (a_n0 kept, the
  ///   baseline estimate relearned at the next stop);
  /// - only the calibration changed: applied from the next magnetometer sample, nothing reset.
  void setParams(const PipelineParams& params);
  /// New navigation frame from the next static period: AHRS re-aligns, DR restarts after it.
  void reinitialise();
  /// Position, velocity and distance to zero; attitude and a_n0 kept.
  void resetTrack();

  const PipelineParams& params() const { return params_; }
  const PipelineCounters& counters() const { return counters_; }
  const ahrs::Ahrs& ahrs() const { return ahrs_; }
  const dr::DeadReckoning& deadReckoning() const { return dr_; }
  /// True once the DR has its a_n0 (the AHRS is aligned).
  bool drActive() const { return dr_started_; }

 private:
  static ahrs::AhrsParams effectiveAhrsParams(const PipelineParams& p);
  static dr::DeadReckoningParams effectiveDrParams(const PipelineParams& p);
  void startDr(const ahrs::AhrsOutput& aligned_output);

  PipelineParams params_;
  ahrs::Ahrs ahrs_;
  dr::DeadReckoning dr_;
  bool dr_started_ = false;
  Eigen::Vector3d acc_nav0_m_s2_ = Eigen::Vector3d::Zero();  ///< a_n0 given to the DR
  Eigen::Matrix3d C_ref_nav_body_ = Eigen::Matrix3d::Identity();
  dr::DeadReckoningOutput last_dr_;  ///< repeated for IMU samples the AHRS rejects
  Eigen::Matrix3d last_C_nav_body_ = Eigen::Matrix3d::Identity();  ///< AHRS, previous sample
  PipelineCounters counters_;
};

}  // namespace sins::pipeline
