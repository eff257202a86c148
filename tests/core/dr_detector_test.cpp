// Skog et al. zero-velocity detectors: test statistics against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dr/zero_velocity_detector.hpp"

namespace sins::dr {
namespace {

DetectorParams params(DetectorType type) {
  DetectorParams p;
  p.type = type;
  p.window_samples = 4;
  p.sigma_acc_m_s2 = 0.1;
  p.sigma_gyro_rad_s = 0.01;
  p.gravity_m_s2 = 9.8;
  p.threshold = 1.0;
  return p;
}

const Eigen::Vector3d kUp(0.0, 0.0, 9.8);

TEST(DrDetector, NotStationaryUntilTheWindowIsFull) {
  ZeroVelocityDetector d(params(DetectorType::kAccMovingVariance));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(d.update(kUp, Eigen::Vector3d::Zero()));
    EXPECT_TRUE(std::isnan(d.statistic()));
  }
  EXPECT_TRUE(d.update(kUp, Eigen::Vector3d::Zero()));
  EXPECT_EQ(d.statistic(), 0.0);
}

TEST(DrDetector, MovingVariance) {
  // x alternates +-0.2: every sample is 0.2 from the mean, T = 0.04 / 0.01 = 4.
  ZeroVelocityDetector d(params(DetectorType::kAccMovingVariance));
  bool stationary = true;
  for (int i = 0; i < 4; ++i) {
    stationary = d.update(kUp + Eigen::Vector3d(i % 2 ? 0.2 : -0.2, 0, 0), {});
  }
  EXPECT_NEAR(d.statistic(), 4.0, 1e-9);
  EXPECT_FALSE(stationary);
}

TEST(DrDetector, AccelerationMagnitude) {
  // |a| = 9.8 + 0.05 on every sample: T = 0.0025 / 0.01 = 0.25 -> stationary.
  ZeroVelocityDetector d(params(DetectorType::kAccMagnitude));
  bool stationary = false;
  for (int i = 0; i < 4; ++i) {
    stationary = d.update(Eigen::Vector3d(0, 0, 9.85), {});
  }
  EXPECT_NEAR(d.statistic(), 0.25, 1e-9);
  EXPECT_TRUE(stationary);
}

TEST(DrDetector, AngularRateEnergyAndGyroBias) {
  // |w| = 0.02 rad/s: T = 4e-4 / 1e-4 = 4; with that rate given as bias, T = 0.
  ZeroVelocityDetector d(params(DetectorType::kAngularRateEnergy));
  const Eigen::Vector3d w(0.0, 0.02, 0.0);
  for (int i = 0; i < 4; ++i) {
    d.update(kUp, w);
  }
  EXPECT_NEAR(d.statistic(), 4.0, 1e-9);
  d.reset();
  d.setGyroBias(w);
  for (int i = 0; i < 4; ++i) {
    d.update(kUp, w);
  }
  EXPECT_NEAR(d.statistic(), 0.0, 1e-12);
}

TEST(DrDetector, GlrtShoe) {
  // Constant a of magnitude 9.9 (gravity direction exact, 0.1 too long) and |w| = 0.01:
  // T = 0.01 / 0.01 + 1e-4 / 1e-4 = 2.
  ZeroVelocityDetector d(params(DetectorType::kGlrtShoe));
  for (int i = 0; i < 4; ++i) {
    d.update(Eigen::Vector3d(0, 0, 9.9), Eigen::Vector3d(0.01, 0, 0));
  }
  EXPECT_NEAR(d.statistic(), 2.0, 1e-9);
  // With g taken as 9.9 (|a_n0| from the alignment) only the rate term is left.
  d.setGravity(9.9);
  d.update(Eigen::Vector3d(0, 0, 9.9), Eigen::Vector3d(0.01, 0, 0));
  EXPECT_NEAR(d.statistic(), 1.0, 1e-9);
}

}  // namespace
}  // namespace sins::dr
