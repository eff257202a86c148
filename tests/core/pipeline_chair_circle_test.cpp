// The fusion pipeline (calibration -> AHRS -> dead reckoning) on the simulator: a magnetometer
// calibration fitted on the calibration tumble, then the chair circle with every ADIS16470 and
// RM3100 error (hard/soft iron included). Attitude and track are compared with the truth in the
// pipeline's own navigation frame; prints the figures and asserts the AHRS and DR issues' bars.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/calib/mag_calibration.hpp"
#include "core/dr/profile.hpp"
#include "core/pipeline/fusion_pipeline.hpp"
#include "core/sim/simulator.hpp"
#include "tests/core/dense_tumble_calibration.hpp"
#include "tests/core/pipeline_truth_support.hpp"

namespace sins::pipeline {
namespace {

using truth::params;
using truth::print;
using truth::run;

constexpr std::uint64_t kSeed = 7;

sim::DeviceConfig device() {
  sim::DeviceConfig d;  // every sensor error, default hard and soft iron
  d.burst32 = true;
  return d;
}

calib::MagCalibration tumbleCalibration() {
  const auto [rec, fit] = test::fitDenseTumble(device(), kSeed);
  for (const auto& why : fit.acceptance.failed_checks)
    std::printf("[pipeline] tumble calibration check failed: %s\n", why.c_str());
  std::printf("[pipeline] tumble calibration: %s, hard-iron error %.3f uT, gaps %.0f %%\n",
              calib::magModelName(fit.calibration.model),
              (fit.calibration.hard_iron_uT - rec.errors.mag.hard_iron_uT).norm(),
              fit.metrics.gaps_percent);
  EXPECT_TRUE(fit.acceptance.accepted);
  EXPECT_LT((fit.calibration.hard_iron_uT - rec.errors.mag.hard_iron_uT).norm(), 1.0);
  return fit.calibration;
}

class PipelineChairCircle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    calibration_ = new calib::MagCalibration(tumbleCalibration());
    recording_ =
        new sim::Recording(sim::simulate(sim::scenarioDefaults("chair-circle"), device(), kSeed));
  }
  static void TearDownTestSuite() {
    delete calibration_;
    delete recording_;
  }
  static calib::MagCalibration* calibration_;
  static sim::Recording* recording_;
};
calib::MagCalibration* PipelineChairCircle::calibration_ = nullptr;
sim::Recording* PipelineChairCircle::recording_ = nullptr;

TEST_F(PipelineChairCircle, MekfEnuWithinBars) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  const auto e =
      run(*recording_, params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *calibration_));
  print("mekf enu, tumble calibration", e);
  EXPECT_NEAR(e.distance_m, 12.42, 0.05);
  EXPECT_GT(e.t_dr_start_s, 1.9);  // after the 2 s alignment
  EXPECT_LT(e.t_dr_start_s, 3.0);
  EXPECT_LT(e.attitude_rms_deg, 1.5);
  EXPECT_LT(e.finalPercent(), 5.0);
  EXPECT_LT(e.max_track_m, 0.05 * e.distance_m);  // a closed circle hides errors at the end
  EXPECT_GT(e.zupt, 0u);
}

TEST_F(PipelineChairCircle, WithoutAccelerometerSuspensionPushesTiltTheAhrs) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  auto p = params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *calibration_);
  const auto with = run(*recording_, p);
  p.suspend_acc_while_moving = false;
  const auto without = run(*recording_, p);
  print("mekf enu, accelerometer not suspended", without);
  EXPECT_GT(without.max_track_m, 3.0 * with.max_track_m);
}

TEST_F(PipelineChairCircle, MekfInitialBodyFrameWithinBars) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  const auto e =
      run(*recording_, params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kInitialBody, *calibration_));
  print("mekf initial, tumble calibration", e);
  EXPECT_LT(e.attitude_rms_deg, 1.5);
  EXPECT_LT(e.finalPercent(), 5.0);
  EXPECT_LT(e.max_track_m, 0.05 * e.distance_m);
}

TEST_F(PipelineChairCircle, MekfNedWithinBars) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  // NED truth: rotate the ENU world by x<->y, z -> -z.
  const auto e_enu =
      run(*recording_, params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *calibration_));
  FusionPipeline ned(params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kNed, *calibration_));
  FusionPipeline enu(params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *calibration_));
  std::size_t next_mag = 0;
  FusionSample s_ned, s_enu;
  for (const auto& imu : recording_->imu) {
    while (next_mag < recording_->mag.size() && recording_->mag[next_mag].t_s <= imu.t_s) {
      ned.processMag(recording_->mag[next_mag]);
      enu.processMag(recording_->mag[next_mag++]);
    }
    s_ned = ned.processImu(imu);
    s_enu = enu.processImu(imu);
  }
  // Same track, expressed in NED: (n, e) = (y_enu, x_enu).
  std::printf("[pipeline] final position enu (%.3f, %.3f) ned (%.3f, %.3f) m\n",
              s_enu.dr.pos_nav_m.x(), s_enu.dr.pos_nav_m.y(), s_ned.dr.pos_nav_m.x(),
              s_ned.dr.pos_nav_m.y());
  EXPECT_NEAR(s_ned.dr.pos_nav_m.x(), s_enu.dr.pos_nav_m.y(), 0.05 * e_enu.distance_m);
  EXPECT_NEAR(s_ned.dr.pos_nav_m.y(), s_enu.dr.pos_nav_m.x(), 0.05 * e_enu.distance_m);
}

TEST_F(PipelineChairCircle, SeedReported) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  const auto e =
      run(*recording_, params(ahrs::AhrsMode::kSeed, ahrs::NavFrame::kEnu, *calibration_));
  print("seed enu, tumble calibration", e);
  EXPECT_LT(e.attitude_rms_deg, 5.0);  // the AHRS issue's bar for the seed filter
}

TEST_F(PipelineChairCircle, UncalibratedMagnetometerIsWorse) {
  ASSERT_TRUE(recording_->ok) << recording_->error;
  const auto cal =
      run(*recording_, params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *calibration_));
  const auto raw =
      run(*recording_, params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, std::nullopt));
  print("mekf enu, no calibration", raw);
  EXPECT_GT(raw.heading_rms_deg, 2.0 * cal.heading_rms_deg);
}

}  // namespace
}  // namespace sins::pipeline
