// AHRS behaviour on small exact synthetic motions (tests/core/ahrs_synthetic.hpp): alignment,
// frames, bias learning, 6-D mode, gates and hold-off, bad input, magnetometer timing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/ahrs/ahrs.hpp"
#include "tests/core/ahrs_synthetic.hpp"

namespace sins::ahrs {
namespace {

using test::SynthConfig;

AhrsParams params(AhrsMode mode, NavFrame frame) {
  AhrsParams p;
  p.mode = mode;
  p.frame = frame;
  return p;
}

TEST(AhrsAlignment, EnuAndNedMatchTruthAfterStaticStart) {
  SynthConfig c;
  c.duration_s = 3.0;
  c.q_world_body0 = quatFromRotationVector(Eigen::Vector3d(0.2, -0.1, 1.3));
  const auto rec = test::synthesize(c);
  for (AhrsMode mode : {AhrsMode::kSeed, AhrsMode::kMekf}) {
    Ahrs enu(params(mode, NavFrame::kEnu));
    const auto out = test::runAhrs(enu, rec.imu, rec.mag);
    ASSERT_TRUE(out.back().aligned);
    EXPECT_TRUE(out.back().aligned_at_rest);
    EXPECT_LT(angleBetween(out.back().q_nav_body, rec.truth.back()), 1e-6);
    Ahrs ned(params(mode, NavFrame::kNed));
    const auto out_ned = test::runAhrs(ned, rec.imu, rec.mag);
    // NED from ENU: x_ned = y_enu, y_ned = x_enu, z_ned = -z_enu.
    Eigen::Matrix3d ned_from_enu;
    ned_from_enu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    const Quat q_ned_truth = quatFromDcm(ned_from_enu * rec.truth.back().toRotationMatrix());
    EXPECT_LT(angleBetween(out_ned.back().q_nav_body, q_ned_truth), 1e-6);
  }
  // Before the 2 s window is complete the output is flagged as not aligned.
  Ahrs a(params(AhrsMode::kMekf, NavFrame::kEnu));
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  EXPECT_FALSE(out[100].aligned);
  EXPECT_EQ(out[100].acc_gate, GateDecision::kNotAligned);
}

TEST(AhrsAlignment, DeclinationRotatesHeading) {
  SynthConfig c;
  c.duration_s = 2.5;
  const auto rec = test::synthesize(c);
  AhrsParams p = params(AhrsMode::kMekf, NavFrame::kEnu);
  p.declination_rad = 10.0 * kDegToRad;
  Ahrs a(p);
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  // Body x points east of magnetic north's frame: yaw (from east, CCW) drops by the declination.
  EXPECT_NEAR(out.back().euler.yaw_rad, -10.0 * kDegToRad, 1e-6);
}

TEST(AhrsAlignment, MovingStartTimesOutWithoutBias) {
  SynthConfig c;
  c.duration_s = 12.0;
  c.omega_body = [](double t) { return Eigen::Vector3d(0.0, 0.0, 0.5 * std::sin(t)); };
  const auto rec = test::synthesize(c);
  Ahrs a(params(AhrsMode::kMekf, NavFrame::kEnu));
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  EXPECT_TRUE(out.back().aligned);
  EXPECT_FALSE(out.back().aligned_at_rest);
  EXPECT_FALSE(out[static_cast<std::size_t>(9.5 * c.imu_rate_hz)].aligned);
}

TEST(AhrsMekf, LearnsGyroBiasAndTracksRotation) {
  SynthConfig c;
  c.duration_s = 90.0;
  c.gyro_bias_rad_s = Eigen::Vector3d(0.004, -0.005, 0.003);
  c.gyro_noise_rad_s = 0.002;
  c.acc_noise_m_s2 = 0.01;
  c.mag_noise_uT = 0.05;
  c.omega_body = [](double t) {
    return t < 3.0 ? Eigen::Vector3d::Zero().eval()
                   : Eigen::Vector3d(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.6);
  };
  const auto rec = test::synthesize(c);
  // Start with the bias hidden from the alignment: add it only after the static window.
  auto imu = rec.imu;
  for (auto& s : imu)
    if (s.t_s < 2.5)
      s.gyro_body_rad_s -= c.gyro_bias_rad_s;
  AhrsParams ap = params(AhrsMode::kMekf, NavFrame::kEnu);
  // The gravity low-pass delays the tilt error by about tau; turning at 0.6 rad/s the whole
  // time, the default 3 s would point the learned bias 100 deg off (core/ahrs/README.md): this
  // test learns it with a low-pass short against the turn.
  ap.acc_lowpass_tau_s = 1.0;
  Ahrs a(ap);
  const auto out = test::runAhrs(a, imu, rec.mag);
  const auto e = test::attitudeErrors(out, rec.truth, 60.0);
  // A turn-on bias change of ~0.4 deg/s hidden from the alignment is learned while moving.
  EXPECT_LT((out.back().gyro_bias_rad_s - c.gyro_bias_rad_s).norm(),
            0.3 * c.gyro_bias_rad_s.norm());
  EXPECT_LT(e.max_total_deg, 1.0);
  EXPECT_EQ(out.back().p_size, 6);
  EXPECT_TRUE(out.back().p_diag.head<6>().allFinite());
}

TEST(AhrsMekf, RestDetectionLearnsBiasQuickly) {
  SynthConfig c;
  c.duration_s = 8.0;
  c.gyro_noise_rad_s = 0.002;
  c.gyro_bias_rad_s = Eigen::Vector3d(0.02, 0.0, -0.01);
  const auto rec = test::synthesize(c);
  auto imu = rec.imu;
  for (auto& s : imu)
    if (s.t_s < 2.5)
      s.gyro_body_rad_s -= c.gyro_bias_rad_s;  // bias appears after alignment (turn-on drift)
  Ahrs a(params(AhrsMode::kMekf, NavFrame::kEnu));
  const auto out = test::runAhrs(a, imu, rec.mag);
  EXPECT_TRUE(out.back().at_rest);
  EXPECT_GT(a.counters().rest_samples, 500u);
  const double err_rest = (out.back().gyro_bias_rad_s - c.gyro_bias_rad_s).norm();
  AhrsParams no_rest = params(AhrsMode::kMekf, NavFrame::kEnu);
  no_rest.rest_min_duration_s = 1e9;
  Ahrs b(no_rest);
  const auto out_b = test::runAhrs(b, imu, rec.mag);
  const double err_no_rest = (out_b.back().gyro_bias_rad_s - c.gyro_bias_rad_s).norm();
  EXPECT_LT(err_rest, 0.15 * c.gyro_bias_rad_s.norm());  // 85 % learned in 5.5 s
  EXPECT_LT(err_rest, 0.5 * err_no_rest);
}

TEST(AhrsMekf, InclinationOnlyModeIgnoresMagnetometer) {
  SynthConfig c;
  c.duration_s = 10.0;
  c.q_world_body0 = quatFromRotationVector(Eigen::Vector3d(0.1, 0.2, 0.7));
  c.mag_disturbance_body_uT = Eigen::Vector3d(30, 30, 30);  // would wreck a 9-D heading
  c.disturbance_t0_s = 4.0;
  c.disturbance_t1_s = 10.0;
  c.omega_body = [](double t) {
    return t < 3.0 ? Eigen::Vector3d::Zero().eval()
                   : Eigen::Vector3d(0.2 * std::sin(t), 0.1, 0.3 * std::cos(t));
  };
  const auto rec = test::synthesize(c);
  AhrsParams p = params(AhrsMode::kMekf, NavFrame::kEnu);
  p.use_magnetometer = false;
  Ahrs a(p);
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  EXPECT_EQ(out.back().mag_gate, GateDecision::kDisabled);
  EXPECT_EQ(a.counters().mag_used, 0u);
  // Tilt is exact; the heading starts at yaw 0 (0.7 rad away from the truth) and is kept.
  const auto e = test::attitudeErrors(out, rec.truth, 2.5);
  EXPECT_LT(e.max_inclination_deg, 0.05);
  EXPECT_NEAR(e.max_heading_deg, 0.7 * kRadToDeg, 3.0);
}

TEST(AhrsSeed, TracksRotationInInitialBodyFrame) {
  SynthConfig c;
  c.duration_s = 20.0;
  c.q_world_body0 = quatFromRotationVector(Eigen::Vector3d(0.3, -0.2, 2.0));
  c.gyro_noise_rad_s = 0.001;
  c.acc_noise_m_s2 = 0.005;
  c.mag_noise_uT = 0.05;
  c.omega_body = [](double t) {
    return t < 3.0 ? Eigen::Vector3d::Zero().eval()
                   : Eigen::Vector3d(0.4 * std::sin(t), 0.3 * std::cos(0.7 * t), 0.5);
  };
  const auto rec = test::synthesize(c);
  Ahrs a(params(AhrsMode::kSeed, NavFrame::kInitialBody));
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  std::vector<Quat> truth_rel;
  for (const Quat& q : rec.truth)
    truth_rel.push_back(rec.truth.front().conjugate() * q);
  const auto e = test::attitudeErrors(out, truth_rel, 2.5,
                                      rec.truth.front().conjugate() * Eigen::Vector3d::UnitZ());
  EXPECT_LT(e.rms_total_deg, 0.3);
  EXPECT_EQ(out.back().p_size, 7);
  EXPECT_GT(out.back().gn_iterations, 0);
  EXPECT_TRUE(out.back().acc_used);
  // Magnetometer at 50 Hz, IMU at 200 Hz: each magnetometer sample is used once.
  EXPECT_NEAR(static_cast<double>(a.counters().mag_used), 50.0 * 17.5, 60.0);
}

TEST(AhrsGates, MagnetIsRejectedAndHoldOffDelaysReopening) {
  SynthConfig c;
  c.duration_s = 10.0;
  c.mag_disturbance_body_uT = Eigen::Vector3d(0, 0, 20);  // changes |m| by ~20 uT
  c.disturbance_t0_s = 4.0;
  c.disturbance_t1_s = 6.0;
  const auto rec = test::synthesize(c);
  for (AhrsMode mode : {AhrsMode::kSeed, AhrsMode::kMekf}) {
    Ahrs a(params(mode, NavFrame::kEnu));
    const auto out = test::runAhrs(a, rec.imu, rec.mag);
    auto at = [&](double t) { return out[static_cast<std::size_t>(t * c.imu_rate_hz)]; };
    EXPECT_EQ(at(5.0).mag_gate, GateDecision::kRejectedNorm);
    EXPECT_FALSE(at(5.0).mag_used);
    EXPECT_EQ(at(6.4).mag_gate, GateDecision::kHoldOff);    // back in tolerance at 6.0 s
    EXPECT_EQ(at(7.2).mag_gate, GateDecision::kUsed);       // hold-off 1 s has passed
    EXPECT_EQ(at(7.21).mag_gate, GateDecision::kNoSample);  // 4 IMU steps per mag sample
    EXPECT_LT(angleBetween(out.back().q_nav_body, rec.truth.back()), 1e-3);
  }
}

TEST(AhrsGates, AccelerationIsRejected) {
  SynthConfig c;
  c.duration_s = 4.0;
  auto rec = test::synthesize(c);
  for (auto& s : rec.imu)
    if (s.t_s > 3.0 && s.t_s < 3.2)
      s.acc_body_m_s2 += Eigen::Vector3d(0, 0, 3.0);  // a 0.3 g bump
  Ahrs a(params(AhrsMode::kSeed, NavFrame::kEnu));
  const auto out = test::runAhrs(a, rec.imu, rec.mag);
  EXPECT_EQ(out[static_cast<std::size_t>(3.1 * c.imu_rate_hz)].acc_gate,
            GateDecision::kRejectedNorm);
  EXPECT_EQ(out[static_cast<std::size_t>(3.25 * c.imu_rate_hz)].acc_gate, GateDecision::kHoldOff);
  EXPECT_EQ(out.back().acc_gate, GateDecision::kUsed);
  EXPECT_LT(angleBetween(out.back().q_nav_body, rec.truth.back()), 1e-6);
}

TEST(AhrsInput, BadSamplesAreCountedAndSkipped) {
  SynthConfig c;
  c.duration_s = 3.0;
  const auto rec = test::synthesize(c);
  for (AhrsMode mode : {AhrsMode::kSeed, AhrsMode::kMekf}) {
    Ahrs a(params(mode, NavFrame::kEnu));
    test::runAhrs(a, rec.imu, rec.mag);
    const Quat before = a.state().last_output.q_nav_body;
    ImuSample bad = rec.imu.back();
    bad.t_s += 0.005;
    bad.gyro_body_rad_s.x() = NAN;
    AhrsOutput o = a.updateImu(bad);
    EXPECT_FALSE(o.input_ok);
    EXPECT_STREQ(o.input_error, "IMU sample has NaN/Inf");
    ImuSample old = rec.imu.back();  // same time again
    o = a.updateImu(old);
    EXPECT_FALSE(o.input_ok);
    EXPECT_STREQ(o.input_error, "IMU time is not increasing");
    ImuSample zero = rec.imu.back();
    zero.t_s += 0.01;
    zero.acc_body_m_s2.setZero();
    EXPECT_FALSE(a.updateImu(zero).input_ok);
    EXPECT_FALSE(a.updateMag(MagSample{3.0, Eigen::Vector3d(NAN, 0, 0)}));
    EXPECT_EQ(a.counters().imu_bad_input, 3u);
    EXPECT_EQ(a.counters().mag_bad_input, 1u);
    EXPECT_TRUE(a.state().last_output.q_nav_body.isApprox(before));
    ImuSample good = rec.imu.back();
    good.t_s += 0.02;
    EXPECT_TRUE(a.updateImu(good).input_ok);
  }
}

}  // namespace
}  // namespace sins::ahrs
