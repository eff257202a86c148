// Degenerate and damaged inputs: a clear error, or the calibration of the usable points with the
// others named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/calib/mag_calibration.hpp"
#include "core/calib_cloud.hpp"

namespace sins::calib {
namespace {

void expectError(const MagCalibrationResult& r, const std::string& words) {
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(words), std::string::npos) << "error was: " << r.error;
}

TEST(CalibDegenerate, TooFewPoints) {
  const auto pts = test::sphereCloud(test::harshTruth(), 9, 0.015, 1);
  expectError(calibrateMagnetometer(pts), "only 9 points: at least 10");
  expectError(calibrateMagnetometer({}), "only 0 points");
}

TEST(CalibDegenerate, NaNAndInfinityAreRejectedByName) {
  const auto clean = test::sphereCloud(test::harshTruth(), 200, 0.015, 2);
  auto pts = clean;
  pts[17].y() = std::numeric_limits<double>::quiet_NaN();
  MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.metrics.nonfinite_count, 1u);
  EXPECT_EQ(r.metrics.sample_count, 200u);
  EXPECT_EQ(r.metrics.inlier_count + r.metrics.outlier_count, 200u);
  EXPECT_NE(r.screening.find("1 sample not finite (NaN or infinite; the first is sample 17), "
                             "rejected"),
            std::string::npos)
      << r.screening;
  // The result is the fit without that point.
  std::vector<Eigen::Vector3d> without(clean);
  without.erase(without.begin() + 17);
  const MagCalibrationResult expected = calibrateMagnetometer(without);
  EXPECT_LT((r.calibration.hard_iron_uT - expected.calibration.hard_iron_uT).norm(), 1e-12);

  pts[17].y() = 1.0;
  pts[3].z() = std::numeric_limits<double>::infinity();
  pts[150].x() = -std::numeric_limits<double>::infinity();
  r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.metrics.nonfinite_count, 2u);
  EXPECT_NE(r.screening.find("2 samples not finite (NaN or infinite; the first is sample 3)"),
            std::string::npos)
      << r.screening;
}

// A board that lay still for most of the recording: 3,000 samples at one spot (0.1 uT noise),
// then 600 turning through the sphere. Nothing is far outside the field; the result is the fit
// of the turning part with the resting samples added, not an error about 600 "far" samples.
TEST(CalibDegenerate, LongRestDoesNotMakeTheRestOfTheSphereFar) {
  const test::CloudTruth truth = test::harshTruth();
  const auto sphere = test::sphereCloud(truth, 600, 0.005, 6);
  std::vector<Eigen::Vector3d> pts;
  std::mt19937 rng(6);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int i = 0; i < 3000; ++i) {
    pts.push_back(sphere[0] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  pts.insert(pts.end(), sphere.begin(), sphere.end());
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.metrics.far_count, 0u) << r.screening;
  EXPECT_TRUE(r.screening.empty()) << r.screening;
  EXPECT_EQ(r.calibration.model, MagModel::kFull);
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 0.5);
}

TEST(CalibDegenerate, MostlyInvalidPointsFailNamingTheCause) {
  auto pts = test::sphereCloud(test::harshTruth(), 200, 0.015, 4);
  for (std::size_t i = 0; i < 80; ++i) {
    pts[i] = Eigen::Vector3d(1e30, -1e30, 1e30);
  }
  expectError(calibrateMagnetometer(pts), "80 samples far outside the field");
  expectError(calibrateMagnetometer(pts), "more than 25 % of the 200 points");
}

TEST(CalibDegenerate, CoplanarCircle) {
  // Turned about the sensor Z axis only: a circle (with 15 nT noise) in a plane.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.015);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 500; ++i) {
    const double a = 0.0126 * i;
    pts.emplace_back(30 + 45 * std::cos(a) + noise(rng), -10 + 40 * std::sin(a) + noise(rng),
                     20 + noise(rng));
  }
  expectError(calibrateMagnetometer(pts), "all points lie on a plane");
  MagCalibrationParams offset_only;
  offset_only.model = MagModel::kOffsetOnly;
  expectError(calibrateMagnetometer(pts, offset_only), "all points lie on a plane");
}

TEST(CalibDegenerate, Collinear) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 100; ++i) {
    pts.push_back(Eigen::Vector3d(1, 2, 3) + 0.5 * i * Eigen::Vector3d(0.3, -0.2, 0.9));
  }
  expectError(calibrateMagnetometer(pts), "all points lie on a line");
}

TEST(CalibDegenerate, IdenticalPoints) {
  const std::vector<Eigen::Vector3d> pts(50, Eigen::Vector3d(10, 20, 30));
  expectError(calibrateMagnetometer(pts), "all points are identical");
}

TEST(CalibDegenerate, HyperboloidCloudIsRejected) {
  // Points on the one-sheet hyperboloid x^2 + y^2 - z^2 = 40^2 (|z| <= 40), shifted.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> lon(-3.14159, 3.14159), zed(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, 0.015);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 2000; ++i) {
    const double z = zed(rng);
    const double rho = std::sqrt(1600.0 + z * z);
    const double a = lon(rng);
    pts.emplace_back(5 + rho * std::cos(a) + noise(rng), -7 + rho * std::sin(a) + noise(rng),
                     3 + z + noise(rng));
  }
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  expectError(r, "do not lie on an ellipsoid");
  EXPECT_NE(r.error.find("hyperboloid"), std::string::npos) << r.error;
  MagCalibrationParams full;
  full.model = MagModel::kFull;
  expectError(calibrateMagnetometer(pts, full), "hyperboloid");
  MagCalibrationParams diagonal;
  diagonal.model = MagModel::kDiagonal;
  expectError(calibrateMagnetometer(pts, diagonal), "hyperboloid");
}

TEST(CalibDegenerate, MismatchedAccelerometerLength) {
  const auto pts = test::sphereCloud(test::harshTruth(), 100, 0.015, 5);
  const std::vector<Eigen::Vector3d> acc(99, Eigen::Vector3d(0, 0, 9.81));
  expectError(calibrateMagnetometer(pts, {}, acc), "paired one to one");
}

}  // namespace
}  // namespace sins::calib
