// The whole pipeline (calibration -> mekf AHRS -> "lab floor" dead reckoning, acceleration
// compensation on: what `fuse` runs by default) on the calibration tumble and the chair circle,
// seeds 1-8. Each seed draws its own sensor errors. The tumble is where the compensation loop
// used to hand the AHRS its own tilt back (5.3 deg RMS on seed 2): the compensation must stay off
// while the body is handled, and stay on for the chair's pushes (the track bars).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/core/dense_tumble_calibration.hpp"
#include "tests/core/pipeline_truth_support.hpp"

namespace sins::pipeline {
namespace {

constexpr double kMekfBarDeg = 1.5;  // issue #5: calibration-tumble and chair-circle

calib::MagCalibration denseTumbleCalibration() {
  return test::fitDenseTumble(sim::DeviceConfig{}, 101).fit.calibration;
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
    std::printf("  accelerometer suspended %llu, off the platform %llu, suspension expired %llu\n",
                static_cast<unsigned long long>(e.counters.acc_suspended),
                static_cast<unsigned long long>(e.counters.acc_off_platform),
                static_cast<unsigned long long>(e.counters.acc_suspension_expired));
    return e;
  }
};
calib::MagCalibration* PipelineMultiSeedTruth::cal_ = nullptr;

TEST_F(PipelineMultiSeedTruth, CalibrationTumbleMekfBelowBarOnEverySeed) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto e = runSeed("calibration-tumble", seed);
    EXPECT_LT(e.attitude_rms_deg, kMekfBarDeg) << "seed " << seed;
    // Handled, not riding a floor: the accelerometer is (almost) never suspended.
    EXPECT_LT(e.counters.acc_suspended, e.counters.imu_samples / 100) << "seed " << seed;
  }
}

TEST_F(PipelineMultiSeedTruth, ChairCircleMekfAndTrackBelowBarsOnEverySeed) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto e = runSeed("chair-circle", seed);
    EXPECT_LT(e.attitude_rms_deg, kMekfBarDeg) << "seed " << seed;
    EXPECT_LT(e.finalPercent(), 5.0) << "seed " << seed;  // the dead-reckoning issue's bar
    EXPECT_LT(e.max_track_m, 0.05 * e.distance_m) << "seed " << seed;
    EXPECT_GT(e.counters.acc_suspended, 10 * e.counters.acc_off_platform) << "seed " << seed;
  }
}

}  // namespace
}  // namespace sins::pipeline
