// Ellipsoid fit against simulated ground truth (the acceptance numbers).
#include <gtest/gtest.h>

#include <cmath>

#include "core/calib/mag_calibration.hpp"
#include "core/calib/quadric_fit.hpp"
#include "core/calib_cloud.hpp"

namespace sins::calib {
namespace {

using test::CloudTruth;

constexpr double kNoise_uT = 0.015;  // 15 nT

double magnitudeSpreadPercent(const MagCalibration& cal, const std::vector<Eigen::Vector3d>& pts) {
  double sum = 0.0, sum_sq = 0.0;
  for (const auto& p : pts) {
    const double r = cal.apply(p).norm();
    sum += r;
    sum_sq += r * r;
  }
  const double n = static_cast<double>(pts.size());
  const double mean = sum / n;
  return 100.0 * std::sqrt(std::max(0.0, sum_sq / n - mean * mean)) / mean;
}

TEST(CalibFit, ApplyIsWTimesRawMinusOffset) {
  MagCalibration cal;
  cal.soft_iron_W << 2, 0, 0, 0, 1, 1, 0, 1, 3;
  cal.hard_iron_uT = Eigen::Vector3d(1, 2, 3);
  const Eigen::Vector3d m = cal.apply(Eigen::Vector3d(2, 4, 6));  // m - b = (1, 2, 3)
  EXPECT_DOUBLE_EQ(m.x(), 2.0);
  EXPECT_DOUBLE_EQ(m.y(), 5.0);
  EXPECT_DOUBLE_EQ(m.z(), 11.0);
}

TEST(CalibFit, FullModelMeetsAcceptanceNumbersWithKnownField) {
  const CloudTruth truth = test::harshTruth();
  const auto pts = test::sphereCloud(truth, 1000, kNoise_uT, 42);
  MagCalibrationParams params;
  params.reference_field_uT = truth.field_uT;
  const MagCalibrationResult r = calibrateMagnetometer(pts, params);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.calibration.model, MagModel::kFull);
  EXPECT_NE(r.model_reason.find("full"), std::string::npos) << r.model_reason;
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 0.1);
  EXPECT_LT(test::relativeFrobenius(r.calibration.soft_iron_W, truth.W), 0.005);
  EXPECT_LT(magnitudeSpreadPercent(r.calibration, pts), 0.1);
  EXPECT_LT(r.metrics.variance_percent, 0.1);
  EXPECT_TRUE(r.acceptance.accepted);
  EXPECT_EQ(r.metrics.outlier_count, 0u);
  EXPECT_LT((r.calibration.soft_iron_W - r.calibration.soft_iron_W.transpose()).norm(), 1e-12);
  // Before calibration the field magnitude is spread widely (the seed's Fig. 3).
  EXPECT_GT(r.metrics.raw_field.std_uT, 10.0 * r.metrics.calibrated_field.std_uT);
  std::printf("[ metrics  ] offset error %.4f uT, W error %.4f %%, |m| std/mean %.4f %%\n",
              (r.calibration.hard_iron_uT - truth.b_uT).norm(),
              100.0 * test::relativeFrobenius(r.calibration.soft_iron_W, truth.W),
              r.metrics.variance_percent);
}

TEST(CalibFit, UnknownFieldGivesUnitDeterminantAndGeometricMeanRadius) {
  const CloudTruth truth = test::harshTruth();
  const auto pts = test::sphereCloud(truth, 2000, kNoise_uT, 7);
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.calibration.soft_iron_W.determinant(), 1.0, 1e-9);
  const double det_true = truth.W.determinant();
  EXPECT_NEAR(r.calibration.field_uT, truth.field_uT / std::cbrt(det_true), 0.01);
  const Eigen::Matrix3d shape_true = truth.W / std::cbrt(det_true);
  EXPECT_LT(test::relativeFrobenius(r.calibration.soft_iron_W, shape_true), 0.005);
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 0.1);
}

TEST(CalibFit, OffsetOnlyOnSphereGivesIdentityAndRadius) {
  CloudTruth truth;
  truth.b_uT = Eigen::Vector3d(-20, 5, 12);
  truth.field_uT = 48.0;
  MagCalibrationParams params;
  params.model = MagModel::kOffsetOnly;
  const MagCalibrationResult r =
      calibrateMagnetometer(test::sphereCloud(truth, 500, 0.0, 3), params);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.calibration.soft_iron_W, Eigen::Matrix3d::Identity());
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 1e-9);
  EXPECT_NEAR(r.calibration.field_uT, 48.0, 1e-9);
  EXPECT_NE(r.model_reason.find("caller"), std::string::npos);
}

TEST(CalibFit, DiagonalModelRecoversAxisScales) {
  CloudTruth truth;
  truth.W = Eigen::Vector3d(1.25, 0.8, 1.05).asDiagonal();
  truth.b_uT = Eigen::Vector3d(10, -30, 50);
  MagCalibrationParams params;
  params.model = MagModel::kDiagonal;
  params.reference_field_uT = truth.field_uT;
  const MagCalibrationResult r =
      calibrateMagnetometer(test::sphereCloud(truth, 1000, kNoise_uT, 11), params);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(test::relativeFrobenius(r.calibration.soft_iron_W, truth.W), 0.002);
  EXPECT_NEAR(r.calibration.soft_iron_W(0, 1), 0.0, 1e-12);  // the model has no cross terms
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 0.05);
}

TEST(CalibFit, OutliersAreRejectedAndCounted) {
  const CloudTruth truth = test::harshTruth();
  auto pts = test::sphereCloud(truth, 2000, kNoise_uT, 5);
  // A disturbance: 60 points (3 %) pushed 5 uT along a fixed direction.
  for (int i = 0; i < 60; ++i) {
    pts[static_cast<std::size_t>(i * 33)] += Eigen::Vector3d(3.0, -4.0, 0.0);
  }
  MagCalibrationParams params;
  params.reference_field_uT = truth.field_uT;
  const MagCalibrationResult r = calibrateMagnetometer(pts, params);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.metrics.outlier_count, 50u);
  EXPECT_LE(r.metrics.outlier_count, 70u);
  EXPECT_EQ(r.metrics.inlier_count + r.metrics.outlier_count, pts.size());
  EXPECT_LT((r.calibration.hard_iron_uT - truth.b_uT).norm(), 0.1);
  EXPECT_LT(test::relativeFrobenius(r.calibration.soft_iron_W, truth.W), 0.005);

  params.outlier_iterations = 0;  // without rejection the same data fit clearly worse
  const MagCalibrationResult plain = calibrateMagnetometer(pts, params);
  ASSERT_TRUE(plain.ok);
  EXPECT_EQ(plain.metrics.outlier_count, 0u);
  EXPECT_GT(plain.metrics.fit_error_uT, 3.0 * r.metrics.fit_error_uT);
}

TEST(CalibFit, HeavilyDisturbedRecordingIsAnError) {
  const CloudTruth truth = test::harshTruth();
  auto pts = test::sphereCloud(truth, 1000, kNoise_uT, 6);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (std::size_t i = 0; i < pts.size(); i += 3) {  // a third of the points disturbed
    pts[i] += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("disturbed"), std::string::npos) << r.error;
}

TEST(CalibFit, DisturbedBeyondRobustBreakdownFailsAcceptance) {
  // Half the points disturbed: the robust sigma itself is inflated, so little is rejected, but
  // the acceptance rule refuses the result in words.
  const CloudTruth truth = test::harshTruth();
  auto pts = test::sphereCloud(truth, 1000, kNoise_uT, 6);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (std::size_t i = 0; i < pts.size(); i += 2) {
    pts[i] += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.acceptance.accepted);
  bool variance_named = false;
  for (const auto& f : r.acceptance.failed_checks) {
    variance_named |= f.find("variance") != std::string::npos;
  }
  EXPECT_TRUE(variance_named);
}

TEST(CalibFit, OffsetSigmaMatchesMonteCarloSpread) {
  CloudTruth truth = test::harshTruth();
  const double noise = 0.5;  // large enough to see the spread above rounding
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_sum = Eigen::Vector3d::Zero();
  constexpr int kRuns = 40;
  MagCalibrationParams params;
  params.outlier_iterations = 0;
  for (int run = 0; run < kRuns; ++run) {
    const auto pts = test::sphereCloud(truth, 1000, noise, 100u + static_cast<unsigned>(run));
    const MagCalibrationResult r = calibrateMagnetometer(pts, params);
    ASSERT_TRUE(r.ok) << r.error;
    sum_sq += (r.calibration.hard_iron_uT - truth.b_uT).cwiseAbs2();
    sigma_sum += r.metrics.hard_iron_sigma_uT;
  }
  const Eigen::Vector3d empirical = (sum_sq / kRuns).cwiseSqrt();
  const Eigen::Vector3d reported = sigma_sum / kRuns;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(reported(k), 0.6 * empirical(k)) << "axis " << k;
    EXPECT_LT(reported(k), 1.6 * empirical(k)) << "axis " << k;
  }
}

TEST(CalibFit, AutoLadderFallsBackOnPoorCoverage) {
  const CloudTruth truth = test::harshTruth();
  // ~40 % of the sphere: 7 parameters.
  const MagCalibrationResult mid =
      calibrateMagnetometer(test::capCloud(truth, 800, 80.0, kNoise_uT, 1));
  ASSERT_TRUE(mid.ok) << mid.error;
  EXPECT_EQ(mid.calibration.model, MagModel::kDiagonal) << mid.model_reason;
  EXPECT_NE(mid.model_reason.find("7 parameters"), std::string::npos) << mid.model_reason;
  // A small cap: offset only.
  const MagCalibrationResult few =
      calibrateMagnetometer(test::capCloud(truth, 300, 40.0, kNoise_uT, 2));
  ASSERT_TRUE(few.ok) << few.error;
  EXPECT_EQ(few.calibration.model, MagModel::kOffsetOnly) << few.model_reason;
  EXPECT_NE(few.model_reason.find("offset only"), std::string::npos) << few.model_reason;
  // Poor coverage is reported by the acceptance rule in words.
  EXPECT_FALSE(few.acceptance.accepted);
  ASSERT_FALSE(few.acceptance.failed_checks.empty());
  EXPECT_NE(few.acceptance.failed_checks.front().find("coverage"), std::string::npos);
}

TEST(CalibFit, FieldOutsideEarthRangeFailsAcceptance) {
  CloudTruth truth;
  truth.field_uT = 120.0;  // a magnet next to the sensor
  const MagCalibrationResult r = calibrateMagnetometer(test::sphereCloud(truth, 1000, 0.02, 8));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.acceptance.accepted);
  ASSERT_EQ(r.acceptance.failed_checks.size(), 1u);
  EXPECT_NE(r.acceptance.failed_checks[0].find("field strength: 120.0 uT"), std::string::npos)
      << r.acceptance.failed_checks[0];
}

TEST(CalibFit, DipAngleFromAccelerometer) {
  // NED: field dips 60 degrees below north; specific force at rest points up (-g along down).
  const double dip = 60.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d m_nav(std::cos(dip), 0.0, std::sin(dip));
  const Eigen::Vector3d f_nav(0.0, 0.0, -9.81);
  const CloudTruth truth = test::harshTruth();
  std::mt19937 rng(21);
  std::vector<Eigen::Vector3d> mag, acc;
  for (int i = 0; i < 1000; ++i) {
    Eigen::Vector3d axis = test::randomUnit(rng);
    std::uniform_real_distribution<double> angle(0.0, 3.14159265358979323846);
    const Eigen::Matrix3d C_nav_body = Eigen::AngleAxisd(angle(rng), axis).toRotationMatrix();
    mag.push_back(test::rawPoint(truth, C_nav_body.transpose() * m_nav, kNoise_uT, rng));
    acc.push_back(C_nav_body.transpose() * f_nav);
  }
  MagCalibrationParams params;
  params.reference_field_uT = truth.field_uT;
  const MagCalibrationResult r = calibrateMagnetometer(mag, params, acc);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.metrics.dip_angle_mean_deg, 60.0, 0.05);
  EXPECT_LT(r.metrics.dip_angle_std_deg, 0.1);
  // Without accelerometer data the dip metrics are not available.
  EXPECT_TRUE(std::isnan(calibrateMagnetometer(mag, params).metrics.dip_angle_mean_deg));
}

}  // namespace
}  // namespace sins::calib
