// The AHRS alone (no dead-reckoning feedback) on the simulator's calibration tumble and chair
// circle, seeds 1-8: each seed draws its own gyro/accelerometer turn-on biases, scale and
// cross-axis errors, so this checks that the bar (mekf < 1.5 deg RMS attitude error)
// does not hold for a lucky seed only. The magnetometer is calibrated once from a dense tumble
// (the hard and soft iron are the device's, not the seed's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/ahrs/ahrs.hpp"
#include "core/calib/mag_calibration.hpp"
#include "core/sim/simulator.hpp"
#include "tests/core/dense_tumble_calibration.hpp"

namespace sins::ahrs {
namespace {

constexpr double kMekfBarDeg = 1.5;  // issue #5: calibration-tumble and chair-circle

calib::MagCalibration denseTumbleCalibration() {
  return test::fitDenseTumble(sim::DeviceConfig{}, 101).fit.calibration;
}

/// RMS angle between the AHRS attitude (ENU, magnetic north) and the truth, over aligned cycles.
double attitudeRmsDeg(const sim::Recording& rec, AhrsMode mode, const calib::MagCalibration& cal) {
  AhrsParams p;
  p.mode = mode;
  p.frame = NavFrame::kEnu;
  Ahrs ahrs(p);
  std::size_t next_mag = 0, n = 0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < rec.imu.size(); ++i) {
    while (next_mag < rec.mag.size() && rec.mag[next_mag].t_s <= rec.imu[i].t_s) {
      MagSample m = rec.mag[next_mag++];
      m.mag_sensor_uT = cal.apply(m.mag_sensor_uT);
      ahrs.updateMag(m);
    }
    const AhrsOutput out = ahrs.updateImu(rec.imu[i]);
    if (!out.aligned)
      continue;
    const double err = angleBetween(out.q_nav_body, rec.truth[i].q_world_body);
    sum_sq += err * err;
    ++n;
  }
  EXPECT_GT(n, rec.imu.size() / 2);
  return std::sqrt(sum_sq / static_cast<double>(std::max<std::size_t>(n, 1))) * kRadToDeg;
}

void checkScenario(const std::string& name, const calib::MagCalibration& cal) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto rec = sim::simulate(sim::scenarioDefaults(name), sim::DeviceConfig{}, seed);
    ASSERT_TRUE(rec.ok) << rec.error;
    const double mekf = attitudeRmsDeg(rec, AhrsMode::kMekf, cal);
    const double seed_mode = attitudeRmsDeg(rec, AhrsMode::kSeed, cal);
    std::printf("[ahrs multi-seed] %-18s seed %llu: mekf %.3f deg, seed %.3f deg RMS\n",
                name.c_str(), static_cast<unsigned long long>(seed), mekf, seed_mode);
    EXPECT_LT(mekf, kMekfBarDeg) << name << " seed " << seed;
  }
}

class AhrsMultiSeedTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cal_ = new calib::MagCalibration(denseTumbleCalibration()); }
  static void TearDownTestSuite() { delete cal_; }
  static calib::MagCalibration* cal_;
};
calib::MagCalibration* AhrsMultiSeedTruth::cal_ = nullptr;

TEST_F(AhrsMultiSeedTruth, CalibrationTumbleMekfBelowBarOnEverySeed) {
  checkScenario("calibration-tumble", *cal_);
}

TEST_F(AhrsMultiSeedTruth, ChairCircleMekfBelowBarOnEverySeed) {
  checkScenario("chair-circle", *cal_);
}

}  // namespace
}  // namespace sins::ahrs
