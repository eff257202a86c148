// Overlapping Allan deviation against known answers: a rate ramp (exact), white noise
// (N / sqrt(tau)), a rate random walk (K sqrt(tau / 3)) and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/analysis/allan.hpp"
#include "tests/core/analysis_noise_gen.hpp"

namespace sins::analysis {
namespace {

TEST(AnalysisAllan, ClusterSizesAreLogSpacedAndDistinct) {
  const std::vector<std::size_t> m = logSpacedClusterSizes(100000, 10, 3.0);
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.front(), 1u);
  EXPECT_LE(m.back(), 100000u / 3u);
  for (std::size_t i = 1; i < m.size(); ++i)
    EXPECT_GT(m[i], m[i - 1]);
  // ~10 per decade over log10(33333) = 4.5 decades, minus the duplicates below m = 10.
  EXPECT_GE(m.size(), 36u);
  EXPECT_LE(m.size(), 46u);
}

TEST(AnalysisAllan, RateRampGivesExactlyRateOfChangeTimesTauOverRootTwo) {
  // x(t) = R t: every second difference of theta is R tau^2, so AVAR = R^2 tau^2 / 2.
  const double period = 0.01;
  const double ramp = 0.3;  // units/s
  std::vector<double> x(5000);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 5.0 + ramp * period * static_cast<double>(k);
  const AllanCurve c = overlappingAllanDeviation(x, period);
  ASSERT_TRUE(c.ok) << c.error;
  for (const AllanPoint& p : c.points)
    EXPECT_NEAR(p.adev, ramp * p.tau_s / std::sqrt(2.0), 1e-9 * (1.0 + p.adev)) << p.tau_s;
}

TEST(AnalysisAllan, WhiteNoiseFollowsMinusHalfSlope) {
  testing::NoiseModel model;
  model.white_per_sqrt_s = 2.0e-3;
  model.offset = 0.7;  // a bias must not matter
  const double period = 0.01;
  const std::vector<double> x = testing::generateRate(model, 400000, period, 11);
  const AllanCurve c = overlappingAllanDeviation(x, period);
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_GT(c.points.size(), 40u);
  for (const AllanPoint& p : c.points) {
    const double expected = model.white_per_sqrt_s / std::sqrt(p.tau_s);
    // Three times the one-sigma bound (plus a little for the discrete m = 1 point).
    EXPECT_NEAR(p.adev / expected, 1.0, 3.0 * p.relative_error + 1e-3) << "tau " << p.tau_s;
    EXPECT_LT(p.adev_low, p.adev);
    EXPECT_GT(p.adev_high, p.adev);
  }
  EXPECT_NEAR(c.points.front().adev, model.white_per_sqrt_s / std::sqrt(period),
              0.005 * c.points.front().adev);
}

TEST(AnalysisAllan, RandomWalkFollowsPlusHalfSlope) {
  testing::NoiseModel model;
  model.random_walk_per_s_sqrt_s = 1.0e-4;
  const double period = 0.01;
  const std::size_t n = 200000;
  // Average the variance over a few independent records: a random walk has few degrees of
  // freedom at long tau.
  const int records = 6;
  std::vector<double> avar_sum;
  std::vector<double> tau;
  for (int r = 0; r < records; ++r) {
    const AllanCurve c =
        overlappingAllanDeviation(testing::generateRate(model, n, period, 100 + r), period);
    ASSERT_TRUE(c.ok) << c.error;
    avar_sum.resize(c.points.size(), 0.0);
    tau.resize(c.points.size());
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      avar_sum[i] += c.points[i].adev * c.points[i].adev;
      tau[i] = c.points[i].tau_s;
    }
  }
  int checked = 0;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (tau[i] < 1.0 || tau[i] > 100.0)  // m >= 100 (continuous limit) and N/m >= 20
      continue;
    const double adev = std::sqrt(avar_sum[i] / records);
    EXPECT_NEAR(adev / (model.random_walk_per_s_sqrt_s * std::sqrt(tau[i] / 3.0)), 1.0, 0.2)
        << "tau " << tau[i];
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(AnalysisAllan, RejectsBadInputWithAReason) {
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_FALSE(overlappingAllanDeviation(two, 0.01).ok);
  std::vector<double> x(100, 1.0);
  EXPECT_FALSE(overlappingAllanDeviation(x, 0.0).ok);
  EXPECT_FALSE(overlappingAllanDeviation(x, std::numeric_limits<double>::quiet_NaN()).ok);
  x[42] = std::numeric_limits<double>::infinity();
  const AllanCurve c = overlappingAllanDeviation(x, 0.01);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.error.find("42"), std::string::npos) << c.error;
}

TEST(AnalysisAllan, ProgressCanStopTheComputation) {
  std::vector<double> x(10000, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = std::sin(0.1 * static_cast<double>(k));
  AllanOptions options;
  int calls = 0;
  options.progress = [&calls](double fraction) {
    EXPECT_GT(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 3;
  };
  const AllanCurve c = overlappingAllanDeviation(x, 0.01, options);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(c.cancelled);
  EXPECT_EQ(c.points.size(), 3u);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace sins::analysis
