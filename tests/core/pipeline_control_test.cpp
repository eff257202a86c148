// FusionPipeline control: DR inactive until aligned, resetTrack, reinitialise, setParams,
// calibration applied to the magnetometer, bad input counted.
#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace sins::pipeline
