// Equal-area sphere cells and the live coverage model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/calib/mag_coverage.hpp"
#include "core/calib/sphere_cells.hpp"
#include "core/calib_cloud.hpp"

namespace sins::calib {
namespace {

TEST(CalibCells, CellsHaveEqualArea) {
  std::mt19937 rng(1);
  CellCounts counts{};
  constexpr int kSamples = 200000;
  for (int i = 0; i < kSamples; ++i) {
    ++counts[static_cast<std::size_t>(sphereCellIndex(test::randomUnit(rng)))];
  }
  // Binomial: expected 2000 per cell, sigma ~44; 6 sigma bounds.
  for (int c = 0; c < kSphereCellCount; ++c) {
    EXPECT_NEAR(counts[static_cast<std::size_t>(c)], kSamples / kSphereCellCount, 270) << c;
  }
}

TEST(CalibCells, CentreLiesInItsOwnCellAndIsUnit) {
  for (int c = 0; c < kSphereCellCount; ++c) {
    const Eigen::Vector3d centre = sphereCellCentre(c);
    EXPECT_NEAR(centre.norm(), 1.0, 1e-12);
    EXPECT_EQ(sphereCellIndex(centre), c);
  }
  EXPECT_EQ(sphereCellIndex(Eigen::Vector3d::Zero()), -1);
  EXPECT_EQ(sphereCellIndex(Eigen::Vector3d(std::nan(""), 0, 1)), -1);
  EXPECT_EQ(sphereCellIndex(Eigen::Vector3d(0, 0, 5)), 9 * kSphereSectors + 5);  // top band
}

TEST(CalibCoverage, UpperHalfCoveredPointsTheMinusZAxisNext) {
  test::CloudTruth truth;
  truth.b_uT = Eigen::Vector3d(25, -40, 10);
  std::mt19937 rng(2);
  MagCoverage coverage;
  EXPECT_EQ(coverage.nextDirectionSentence(),
            "Start turning the board slowly through all orientations.");
  MagCalibration cal;  // a fit exists: directions are taken about its centre
  cal.hard_iron_uT = truth.b_uT;
  cal.field_uT = truth.field_uT;
  coverage.setCalibration(cal);
  EXPECT_EQ(coverage.centreSource(), CoverageCentre::kCalibration);
  for (int i = 0; i < 3000; ++i) {
    Eigen::Vector3d u = test::randomUnit(rng);
    u.z() = std::abs(u.z());
    coverage.addPoint(test::rawPoint(truth, u, 0.015, rng));
  }
  EXPECT_EQ(coverage.coveredCells(), 50);
  for (int c = 0; c < 50; ++c) {  // the lower five bands are empty
    EXPECT_EQ(coverage.cellCounts()[static_cast<std::size_t>(c)], 0) << c;
  }
  const Eigen::Vector3d next = coverage.nextDirection();
  EXPECT_NEAR(next.norm(), 1.0, 1e-9);
  EXPECT_LT(next.z(), -0.85);
  const std::string sentence = coverage.nextDirectionSentence();
  EXPECT_NE(sentence.find("Turn the board so that its -Z axis points along the Earth's field"),
            std::string::npos)
      << sentence;
}

TEST(CalibCoverage, MinMaxCentreBinsBeforeAnyFit) {
  test::CloudTruth truth;
  truth.b_uT = Eigen::Vector3d(-15, 30, 45);
  std::mt19937 rng(4);
  MagCoverage coverage;
  // Everything except the cap around +X, plus the +X pole itself so min/max sees the x range.
  coverage.addPoint(test::rawPoint(truth, Eigen::Vector3d(1, 0, 0), 0.015, rng));
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d u = test::randomUnit(rng);
    if (u.x() < 0.5) {
      coverage.addPoint(test::rawPoint(truth, u, 0.015, rng));
    }
  }
  EXPECT_EQ(coverage.centreSource(), CoverageCentre::kMinMaxMidpoint);
  EXPECT_LT((coverage.centre_uT() - truth.b_uT).norm(), 1.0);
  // 75 % of the sphere has points; cells straddling the cap's edge count as covered.
  EXPECT_GT(coverage.coveredPercent(), 74.0);
  EXPECT_LT(coverage.coveredPercent(), 90.0);
  EXPECT_GT(coverage.nextDirection().x(), 0.6);
}

TEST(CalibCoverage, FullSphereIsCoveredAndSaysSo) {
  const test::CloudTruth truth = test::harshTruth();
  MagCoverage coverage;
  for (const auto& p : test::sphereCloud(truth, 5000, 0.015, 3)) {
    coverage.addPoint(p);
  }
  EXPECT_EQ(coverage.coveredCells(), kSphereCellCount);
  EXPECT_TRUE(coverage.nextDirection().isZero());
  EXPECT_NE(coverage.nextDirectionSentence().find("Every orientation is covered"),
            std::string::npos);
  // The min/max midpoint of an ellipsoid cloud is its centre (to the sampling of the extremes).
  EXPECT_LT((coverage.centre_uT() - truth.b_uT).norm(), 2.0);
}

TEST(CalibCoverage, NonFinitePointsAreRefusedAndCounted) {
  MagCoverage coverage;
  EXPECT_FALSE(coverage.addPoint(Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0)));
  EXPECT_FALSE(coverage.addPoint(Eigen::Vector3d(0, std::nan(""), 0)));
  EXPECT_TRUE(coverage.addPoint(Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(coverage.state().rejected_count, 2u);
  EXPECT_EQ(coverage.state().points_uT.size(), 1u);
}

TEST(CalibCoverage, DescribesAxesInWords) {
  EXPECT_EQ(describeSensorAxis(Eigen::Vector3d(0.1, 0.05, 0.99)), "+Z");
  EXPECT_EQ(describeSensorAxis(Eigen::Vector3d(-0.8, 0.6, 0.0)), "-X tilted towards +Y");
  EXPECT_EQ(describeSensorAxis(Eigen::Vector3d(0.0, -1.0, 0.2)), "-Y");
}

}  // namespace
}  // namespace sins::calib
