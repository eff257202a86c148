// The whole pipeline (calibration -> mekf AHRS -> "lab floor" dead reckoning, acceleration
// compensation on: what `fuse` runs by default) on the calibration tumble and the chair circle,
// seeds 1-8. Each seed draws its own sensor errors. The tumble is where the compensation loop
// used to hand the AHRS its own tilt back (5.3 deg RMS on seed 2): the compensation must stay off
// while the body is handled, and stay on for the chair's pushes (the track bars).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/core/pipeline_truth_support.hpp"

namespace sins::pipeline {
namespace {

constexpr double kMekfBarDeg = 1.5;  // issue #5: calibration-tumble and chair-circle

calib::MagCalibration denseTumbleCalibration() {
  auto s = sim::scenarioDefaults("calibration-tumble");
  s.poses = 100;  // the default 20 poses leave too much of the sphere empty for the fit
  s.tumble_stop_s = 0.1;
  s.duration_s = 120;
  const auto rec = sim::simulate(s, sim::DeviceConfig{}, 101);
  EXPECT_TRUE(rec.ok) << rec.error;
  std::vector<Eigen::Vector3d> points;
  for (const auto& m : rec.mag)
    points.push_back(m.mag_sensor_uT);
  const auto fit = calib::calibrateMagnetometer(points);
  EXPECT_TRUE(fit.ok) << fit.error;
  return fit.calibration;
}

class PipelineMultiSeedTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cal_ = new calib::MagCalibration(denseTumbleCalibration()); }
  static void TearDownTestSuite() { delete cal_; }
  static calib::MagCalibration* cal_;

  static truth::RunErrors runSeed(const std::string& scenario, std::uint64_t seed) {
    const auto rec = sim::simulate(sim::scenarioDefaults(scenario), sim::DeviceConfig{}, seed);
    EXPECT_TRUE(rec.ok) << rec.error;
    const auto p = truth::params(ahrs::AhrsMode::kMekf, ahrs::NavFrame::kEnu, *cal_);
    const auto e = truth::run(rec, p);
    std::printf("[pipeline multi-seed] %-18s seed %llu: ", scenario.c_str(),
                static_cast<unsigned long long>(seed));
    truth::print("mekf enu, lab floor", e);
    return e;
  }
};
calib::MagCalibration* PipelineMultiSeedTruth::cal_ = nullptr;

TEST_F(PipelineMultiSeedTruth, CalibrationTumbleMekfBelowBarOnEverySeed) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
    EXPECT_LT(runSeed("calibration-tumble", seed).attitude_rms_deg, kMekfBarDeg) << "seed " << seed;
}

TEST_F(PipelineMultiSeedTruth, ChairCircleMekfAndTrackBelowBarsOnEverySeed) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto e = runSeed("chair-circle", seed);
    EXPECT_LT(e.attitude_rms_deg, kMekfBarDeg) << "seed " << seed;
    EXPECT_LT(e.finalPercent(), 5.0) << "seed " << seed;  // the dead-reckoning issue's bar
    EXPECT_LT(e.max_track_m, 0.05 * e.distance_m) << "seed " << seed;
  }
}

}  // namespace
}  // namespace sins::pipeline
