// FusionPipeline control: DR inactive until aligned, resetTrack, reinitialise, setParams,
// calibration applied to the magnetometer, bad input counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/dr/profile.hpp"
#include "core/pipeline/fusion_pipeline.hpp"

namespace sins::pipeline {
namespace {

ImuSample still(double t_s) {
  ImuSample s;
  s.t_s = t_s;
  s.acc_body_m_s2 = {0.0, 0.0, kStandardGravity_m_s2};
  return s;
}

/// Pushed along body x at a_x for `push_s`, then still (no rotation).
ImuSample pushed(double t_s, double a_x) {
  ImuSample s = still(t_s);
  s.acc_body_m_s2.x() = a_x;
  return s;
}

MagSample mag(double t_s, const Eigen::Vector3d& m) {
  MagSample s;
  s.t_s = t_s;
  s.mag_sensor_uT = m;
  return s;
}

constexpr double kDt = 0.005;
const Eigen::Vector3d kField(0.0, 25.0, -43.3);  // ENU field 50 uT, dip 60 deg (body = ENU)

FusionSample runStill(FusionPipeline& p, double t0, double t1) {
  FusionSample s;
  for (double t = t0; t < t1; t += kDt) {
    p.processMag(mag(t, kField));
    s = p.processImu(still(t));
  }
  return s;
}

/// Pushed along body x with a sin^2 bump of `peak` m/s^2 over [t0, t0 + duration) (never constant,
/// so the "acceleration unchanged" rule does not call it a stop), still otherwise.
ImuSample bumpPush(double t_s, double t0, double duration, double peak) {
  const double u = (t_s - t0) / duration;
  if (u < 0.0 || u >= 1.0)
    return still(t_s);
  const double s = std::sin(kPi * u);
  return pushed(t_s, peak * s * s);
}

/// Tilt (rad) of the AHRS attitude from level: the body is level in these runs.
double tiltRad(const FusionSample& s) {
  return std::acos(std::clamp(s.ahrs.C_nav_body(2, 2), -1.0, 1.0));
}

PipelineParams enuParams() {
  PipelineParams p;
  p.ahrs.frame = ahrs::NavFrame::kEnu;
  p.dr = dr::builtinProfile("lab floor").profile.params;
  return p;
}

TEST(PipelineControl, DrInactiveUntilAligned) {
  FusionPipeline p(enuParams());
  const FusionSample first = p.processImu(still(0.0));
  EXPECT_FALSE(first.ahrs.aligned);
  EXPECT_FALSE(first.dr_active);
  const FusionSample later = runStill(p, kDt, 3.0);
  EXPECT_TRUE(later.ahrs.aligned);
  EXPECT_TRUE(later.dr_active);
  EXPECT_TRUE(p.drActive());
  // a_n0 = measured |a| along ENU up: at rest the eq. 14 acceleration is zero.
  EXPECT_NEAR(p.deadReckoning().state().acc_nav0_m_s2.z(), kStandardGravity_m_s2, 1e-9);
  EXPECT_LT(later.dr.acc_nav_raw_m_s2.norm(), 1e-6);
  EXPECT_LT(later.dr.pos_nav_m.norm(), 1e-9);
  EXPECT_GT(p.counters().dr_samples, 0u);
  EXPECT_LT(p.counters().dr_samples, p.counters().imu_samples);
}

TEST(PipelineControl, PushMovesAlongEastAndResetTrackZeroesIt) {
  auto params = enuParams();
  params.dr.zupt_mode = dr::ZuptMode::kOff;
  params.dr.baseline_cancellation = false;
  // The push (|a| - g = 0.013 m/s^2) is gated out, so the attitude stays level and the whole
  // push shows in a_n.
  params.ahrs.acc_norm_tolerance_m_s2 = 0.005;
  FusionPipeline p(params);
  runStill(p, 0.0, 3.0);
  FusionSample s;
  double t = 3.0;
  for (; t < 4.0; t += kDt) {  // 0.5 m/s^2 along body x = east (body = ENU at rest)
    p.processMag(mag(t, kField));
    s = p.processImu(pushed(t, 0.5));
  }
  EXPECT_NEAR(s.dr.vel_nav_m_s.x(), 0.5, 0.02);
  EXPECT_NEAR(s.dr.pos_nav_m.x(), 0.25, 0.02);
  EXPECT_NEAR(s.dr.pos_nav_m.y(), 0.0, 0.01);
  const Quat q_before = s.ahrs.q_nav_body;
  p.resetTrack();
  EXPECT_EQ(p.counters().track_resets, 1u);
  p.processMag(mag(t, kField));
  s = p.processImu(still(t));
  EXPECT_TRUE(s.dr_active);
  EXPECT_LT(s.dr.pos_nav_m.norm(), 1e-9);
  EXPECT_LT(s.dr.vel_nav_m_s.norm(), 1e-9);
  EXPECT_LT(angleBetween(s.ahrs.q_nav_body, q_before), 0.01);  // attitude kept
}

TEST(PipelineControl, ReinitialiseWaitsForANewAlignment) {
  FusionPipeline p(enuParams());
  runStill(p, 0.0, 3.0);
  ASSERT_TRUE(p.drActive());
  p.reinitialise();
  EXPECT_FALSE(p.drActive());
  FusionSample s = p.processImu(still(3.0));
  EXPECT_FALSE(s.ahrs.aligned);
  EXPECT_FALSE(s.dr_active);
  s = runStill(p, 3.0 + kDt, 6.0);
  EXPECT_TRUE(s.dr_active);
  EXPECT_EQ(p.counters().reinitialisations, 1u);
}

TEST(PipelineControl, SetParamsFrameChangeRealignsDrChangeKeepsAttitude) {
  FusionPipeline p(enuParams());
  runStill(p, 0.0, 3.0);
  auto dr_only = enuParams();
  dr_only.dr.max_acc_m_s2 = 2.0;
  p.setParams(dr_only);
  EXPECT_TRUE(p.drActive());  // same frame, a_n0 kept
  EXPECT_EQ(p.deadReckoning().params().max_acc_m_s2, 2.0);
  EXPECT_EQ(p.counters().reinitialisations, 0u);
  EXPECT_TRUE(p.ahrs().state().aligned);

  auto ned = dr_only;
  ned.ahrs.frame = ahrs::NavFrame::kNed;
  p.setParams(ned);
  EXPECT_FALSE(p.drActive());
  EXPECT_FALSE(p.ahrs().state().aligned);
  EXPECT_EQ(p.counters().reinitialisations, 1u);
  const FusionSample s = runStill(p, 3.0, 6.0);
  EXPECT_TRUE(s.dr_active);
  EXPECT_NEAR(p.deadReckoning().state().acc_nav0_m_s2.z(), -kStandardGravity_m_s2, 1e-9);
  EXPECT_EQ(s.ahrs.frame, ahrs::NavFrame::kNed);

  // The DR always takes a_n0 from the AHRS, whatever the profile says.
  EXPECT_EQ(p.deadReckoning().params().initial_specific_force, dr::InitialSpecificForce::kExternal);
}

TEST(PipelineControl, CalibrationAppliedToRawMagnetometer) {
  // Raw = field / 2 + offset: the calibration undoes it, so the AHRS sees |m| = 50 uT.
  const Eigen::Vector3d offset(30.0, -20.0, 10.0);
  calib::MagCalibration cal;
  cal.hard_iron_uT = offset;
  cal.soft_iron_W = 2.0 * Eigen::Matrix3d::Identity();
  cal.field_uT = 50.0;
  auto params = enuParams();
  params.mag_calibration = cal;
  FusionPipeline p(params);
  for (double t = 0.0; t < 3.0; t += kDt) {
    p.processMag(mag(t, 0.5 * kField + offset));
    p.processImu(still(t));
  }
  EXPECT_NEAR(p.ahrs().state().mag_ref_norm_uT, kField.norm(), 1e-6);
  EXPECT_NEAR(p.ahrs().state().last_output.euler.yaw_rad, 0.0, 1e-3);  // body x = east: yaw 0
  EXPECT_GT(p.ahrs().counters().mag_used, 0u);
}

TEST(PipelineControl, NoGatesOverridesAhrsGates) {
  auto params = enuParams();
  params.gates_enabled = false;
  FusionPipeline p(params);
  EXPECT_FALSE(p.ahrs().params().gates_enabled);
  params.gates_enabled = true;
  p.setParams(params);
  EXPECT_TRUE(p.ahrs().params().gates_enabled);
}

TEST(PipelineControl, BadInputCountedNotCrashing) {
  FusionPipeline p(enuParams());
  runStill(p, 0.0, 3.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ImuSample bad = still(3.0);
  bad.acc_body_m_s2.x() = nan;
  const FusionSample s = p.processImu(bad);
  EXPECT_FALSE(s.ahrs.input_ok);
  EXPECT_TRUE(s.dr_active);
  EXPECT_TRUE(s.dr.pos_nav_m.allFinite());
  p.processImu(still(2.0));  // time going backwards
  p.processMag(mag(3.0, Eigen::Vector3d(nan, 0.0, 0.0)));
  p.processMag(mag(3.0, Eigen::Vector3d::Zero()));
  EXPECT_EQ(p.counters().imu_rejected, 2u);
  EXPECT_EQ(p.counters().mag_rejected, 2u);
  const FusionSample ok = p.processImu(still(3.0 + kDt));
  EXPECT_TRUE(ok.ahrs.input_ok);
  EXPECT_TRUE(ok.dr.pos_nav_m.allFinite());
}

TEST(PipelineControl, PushSuspendsTheAccelerometerSoTheTiltStaysLevel) {
  // A 0.8 m/s^2 push over 3 s on a level floor: | |a| - g | <= 0.033 m/s^2 passes the AHRS's
  // norm gate, yet the direction is off by up to 4.7 deg.
  for (const bool suspend : {true, false}) {
    auto params = enuParams();
    params.suspend_acc_while_moving = suspend;
    FusionPipeline p(params);
    runStill(p, 0.0, 3.0);
    double max_tilt_rad = 0.0;
    std::uint64_t suspended_cycles = 0;
    for (double t = 3.0; t < 6.0; t += kDt) {
      p.processMag(mag(t, kField));
      const FusionSample s = p.processImu(bumpPush(t, 3.0, 3.0, 0.8));
      max_tilt_rad = std::max(max_tilt_rad, tiltRad(s));
      if (s.acc_suspended) {
        EXPECT_EQ(s.ahrs.acc_gate, ahrs::GateDecision::kSuspendedMotion);
        ++suspended_cycles;
      }
    }
    if (suspend) {
      // While the push's acceleration exceeds suspension_min_acc_m_s2 (0.8 sin^2 > 0.1 over
      // 77 % of it), after suspension_min_push_s.
      const double pushed_s = (1.0 - 2.0 * std::asin(std::sqrt(0.1 / 0.8)) / kPi) * 3.0;
      EXPECT_GT(suspended_cycles, 0.9 * (pushed_s - params.suspension_min_push_s) / kDt);
      EXPECT_EQ(p.counters().acc_suspended, suspended_cycles);
      EXPECT_EQ(p.ahrs().counters().acc_suspended, suspended_cycles);
      EXPECT_LT(max_tilt_rad, 0.05 * kDegToRad);
      std::printf("[pipeline] push, suspended %llu cycles, max tilt %.4f deg\n",
                  (unsigned long long)suspended_cycles, max_tilt_rad / kDegToRad);
    } else {
      EXPECT_EQ(suspended_cycles, 0u);
      EXPECT_EQ(p.counters().acc_suspended, 0u);
      EXPECT_GT(max_tilt_rad, 0.5 * kDegToRad);  // what the suspension prevents
      std::printf("[pipeline] push, not suspended, max tilt %.4f deg\n", max_tilt_rad / kDegToRad);
    }
    EXPECT_GT(p.deadReckoning().state().distance_m, 0.5);
  }
}

TEST(PipelineControl, SuspensionEndsAtItsLimit) {
  auto params = enuParams();
  params.max_acc_suspension_s = 0.5;
  FusionPipeline p(params);
  runStill(p, 0.0, 3.0);
  FusionSample s;
  for (double t = 3.0; t < 5.0; t += kDt) {
    p.processMag(mag(t, kField));
    s = p.processImu(bumpPush(t, 3.0, 3.0, 0.8));
  }
  EXPECT_FALSE(s.acc_suspended);  // still moving, but suspended for longer than 0.5 s
  EXPECT_EQ(s.ahrs.acc_gate, ahrs::GateDecision::kUsed);
  EXPECT_GT(p.counters().acc_suspension_expired, 0u);
  EXPECT_LE(p.counters().acc_suspended * kDt, 0.5 + 2 * kDt);
}

/// Suspended cycles while, after alignment, the body rolls 40 deg about x at 20 deg/s while
/// moved along x (a hand turning it), then holds still, tilted.
std::uint64_t suspendedCyclesWhileRolling(const PipelineParams& params) {
  FusionPipeline p(params);
  runStill(p, 0.0, 3.0);
  const double rate = 20.0 * kDegToRad;
  double roll = 0.0;
  std::uint64_t suspended = 0;
  for (double t = 3.0; t < 8.0; t += kDt) {
    ImuSample imu = still(t);
    if (t < 5.0) {
      imu.gyro_body_rad_s.x() = rate;
      roll = rate * (t - 3.0);
    }
    const Eigen::Matrix3d C_world_body =
        Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    // The hand also moves the sensor: a sin^2 bump of 0.5 m/s^2 along x during the roll.
    const double bump = t < 5.0 ? std::pow(std::sin(kPi * (t - 3.0) / 2.0), 2) : 0.0;
    const Eigen::Vector3d specific_force_world(0.5 * bump, 0.0, kStandardGravity_m_s2);
    imu.acc_body_m_s2 = C_world_body.transpose() * specific_force_world;
    p.processMag(mag(t, C_world_body.transpose() * kField));
    const FusionSample s = p.processImu(imu);
    if (s.acc_suspended)
      ++suspended;
    EXPECT_NEAR(s.ahrs.euler.roll_rad, roll, 3.0 * kDegToRad) << t;
  }
  EXPECT_EQ(p.ahrs().counters().acc_suspended, suspended);
  return suspended;
}

TEST(PipelineControl, TurningAboutAHorizontalAxisIsOffThePlatform) {
  // The DR calls the roll motion (its acceleration is the AHRS's tilt error), but the
  // accelerometer stays in use during the roll, while tilted and for the hold-off after.
  EXPECT_EQ(suspendedCyclesWhileRolling(enuParams()), 0u);
  auto no_platform_test = enuParams();
  no_platform_test.platform_max_tilt_rad = kPi;
  no_platform_test.platform_max_tilt_rate_rad_s = 1e9;
  EXPECT_GT(suspendedCyclesWhileRolling(no_platform_test), 0u);  // what the test prevents
}

}  // namespace
}  // namespace sins::pipeline
