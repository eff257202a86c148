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

TEST(DrDetector, Mbgtd) {
  // Three samples at g and the last 0.3 m/s^2 away: the largest block mean distance is 0.3
  // (e.g. [a0] against [a3]), T = 0.09 / 0.01 = 9.
  ZeroVelocityDetector d(params(DetectorType::kMbgtd));
  for (int i = 0; i < 3; ++i) {
    d.update(kUp, {});
  }
  EXPECT_FALSE(d.update(kUp + Eigen::Vector3d(0.3, 0, 0), {}));
  EXPECT_NEAR(d.statistic(), 9.0, 1e-9);
  // Blocks follow time order: with the odd sample third of four, the best split ([a0 a1]
  // against [a2 a3], or [a0] against [a2 a3]) has mean distance 0.15, T = 2.25.
  d.update(kUp, {});
  EXPECT_NEAR(d.statistic(), 2.25, 1e-9);
  for (int i = 0; i < 3; ++i) {
    d.update(kUp, {});
  }
  EXPECT_NEAR(d.statistic(), 0.0, 1e-12);
}

TEST(DrDetector, AngularRateEnergyWhateverTheType) {
  ZeroVelocityDetector d(params(DetectorType::kAccMovingVariance));
  for (int i = 0; i < 4; ++i) {
    d.update(kUp, Eigen::Vector3d(0.0, 0.02, 0.0));
  }
  EXPECT_NEAR(d.angularRateEnergy(), 4.0, 1e-9);  // (0.02 / 0.01)^2
}

// Alternating +-a on x and +-w on y: consecutive differences 2a, so the white-noise estimate is
// sqrt(4 a^2 / 2) = sqrt(2) a on that axis and a sqrt(2/3) as the RMS over the three axes.
void feedAlternating(ZeroVelocityDetector& d, int n, double a, double w) {
  for (int i = 0; i < n; ++i) {
    const double sign = i % 2 ? 1.0 : -1.0;
    d.update(kUp + Eigen::Vector3d(sign * a, 0, 0), Eigen::Vector3d(0, sign * w, 0));
  }
}

TEST(DrDetector, NoiseMeasuredOnTheFirstStillRun) {
  DetectorParams p = params(DetectorType::kGlrtShoe);
  p.threshold = 1e9;  // every window is stationary
  p.noise_source = NoiseSource::kFirstStillWindow;
  p.noise_window_samples = 100;
  ZeroVelocityDetector d(p);
  feedAlternating(d, 3 + 99, 0.05, 0.002);  // 3 samples fill the window, then 99 decisions
  EXPECT_EQ(d.noiseMeasurements(), 0);
  EXPECT_EQ(d.sigmaAcc(), 0.1);  // still the given values
  feedAlternating(d, 1, 0.05, 0.002);
  ASSERT_EQ(d.noiseMeasurements(), 1);
  const double k = std::sqrt(2.0 / 3.0);
  EXPECT_NEAR(d.sigmaAcc(), 0.05 * k, 1e-12);
  EXPECT_NEAR(d.sigmaGyro(), 0.002 * k, 1e-12);
  // Not adaptive: later still runs leave the measurement alone.
  feedAlternating(d, 300, 0.5, 0.02);
  EXPECT_EQ(d.noiseMeasurements(), 1);
  EXPECT_NEAR(d.sigmaAcc(), 0.05 * k, 1e-12);
}

TEST(DrDetector, AdaptiveNoiseFollowsLaterStillRuns) {
  DetectorParams p = params(DetectorType::kGlrtShoe);
  p.threshold = 1e9;
  p.noise_source = NoiseSource::kFirstStillWindow;
  p.noise_window_samples = 100;
  p.adaptive_noise = true;
  p.noise_adapt_weight = 0.5;
  ZeroVelocityDetector d(p);
  feedAlternating(d, 3 + 100, 0.05, 0.002);
  ASSERT_EQ(d.noiseMeasurements(), 1);
  feedAlternating(d, 100, 0.15, 0.006);  // three times noisier: halfway there
  ASSERT_EQ(d.noiseMeasurements(), 2);
  const double k = std::sqrt(2.0 / 3.0);
  EXPECT_NEAR(d.sigmaAcc(), 0.10 * k, 1e-9);
  EXPECT_NEAR(d.sigmaGyro(), 0.004 * k, 1e-9);
}

TEST(DrDetector, NoiseIsNotMeasuredWhileMoving) {
  DetectorParams p = params(DetectorType::kAccMovingVariance);
  p.threshold = 0.5;  // the alternating 0.2 m/s^2 (T = 4) is motion
  p.noise_source = NoiseSource::kFirstStillWindow;
  p.noise_window_samples = 10;
  ZeroVelocityDetector d(p);
  feedAlternating(d, 200, 0.2, 0.0);
  EXPECT_EQ(d.noiseMeasurements(), 0);
  EXPECT_EQ(d.sigmaAcc(), 0.1);
}

}  // namespace
}  // namespace sins::dr
