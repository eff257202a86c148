// Static statistics against hand-computed values: mean, std, covariance, noise density, timing,
// temperature, and the handling of NaN samples and bad timestamps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/analysis/static_analysis.hpp"
#include "tests/core/analysis_noise_gen.hpp"

namespace sins::analysis {
namespace {

TEST(AnalysisStatic, HandComputedStatistics) {
  // gyro x alternates +-a about b: mean b, std a*sqrt(n/(n-1)); gyro y = -gyro x (covariance -var).
  const int n = 1000;
  const double a = 0.01;
  const double b = 0.002;
  std::vector<ImuSample> s(n);
  for (int k = 0; k < n; ++k) {
    s[k].t_s = 0.005 * k;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    s[k].gyro_body_rad_s = {b + sign * a, -b - sign * a, 0.0};
    s[k].acc_body_m_s2 = {0.0, 0.0, -9.81};
    s[k].temperature_c = k < n / 2 ? 30.0 : 32.0;
  }
  const StaticAnalysis r = analyzeStatic(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.sample_rate_hz, 200.0, 1e-9);
  EXPECT_NEAR(r.duration_s, 0.005 * (n - 1), 1e-12);
  EXPECT_EQ(r.timestamp_gaps, 0u);
  EXPECT_NEAR(r.gyro.mean.x(), b, 1e-15);
  EXPECT_NEAR(r.gyro.mean.y(), -b, 1e-15);
  const double var = a * a * n / (n - 1.0);
  EXPECT_NEAR(r.gyro.covariance(0, 0), var, 1e-15);
  EXPECT_NEAR(r.gyro.covariance(0, 1), -var, 1e-15);
  EXPECT_NEAR(r.gyro.covariance(1, 0), -var, 1e-15);
  EXPECT_EQ(r.gyro.std.z(), 0.0);
  EXPECT_NEAR(r.gyro.noise_density_per_sqrt_hz.x(), std::sqrt(var) * std::sqrt(2.0 / 200.0), 1e-15);
  EXPECT_NEAR(r.r0_gyro_rad2_s2().x(), var, 1e-15);
  EXPECT_NEAR(r.acc_norm_mean_m_s2, 9.81, 1e-12);
  ASSERT_TRUE(r.temperature.present);
  EXPECT_NEAR(r.temperature.mean_c, 31.0, 1e-12);
  EXPECT_EQ(r.temperature.min_c, 30.0);
  EXPECT_EQ(r.temperature.max_c, 32.0);
}

TEST(AnalysisStatic, WhiteNoiseDensityMatchesTheGenerator) {
  // One-sided density of white noise with Allan coefficient N is N * sqrt(2).
  testing::NoiseModel model;
  model.white_per_sqrt_s = 1e-4;
  const std::vector<double> x = testing::generateRate(model, 100000, 0.01, 5);
  std::vector<ImuSample> s(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    s[k].t_s = 0.01 * static_cast<double>(k);
    s[k].gyro_body_rad_s.setConstant(x[k]);
    s[k].temperature_c = std::numeric_limits<double>::quiet_NaN();
  }
  const StaticAnalysis r = analyzeStatic(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.gyro.noise_density_per_sqrt_hz.x() / (std::sqrt(2.0) * 1e-4), 1.0, 0.01);
  EXPECT_FALSE(r.temperature.present);
}

TEST(AnalysisStatic, DropsNonFiniteSamplesAndCountsTimingFaults) {
  std::vector<ImuSample> s(100);
  for (int k = 0; k < 100; ++k) {
    s[k].t_s = 0.01 * k + (k >= 50 ? 0.05 : 0.0);  // one gap of 5 samples
    s[k].gyro_body_rad_s.setConstant(k % 2 ? 1.0 : -1.0);
  }
  s[10].gyro_body_rad_s.y() = std::numeric_limits<double>::quiet_NaN();
  s[20].acc_body_m_s2.z() = std::numeric_limits<double>::infinity();
  s[30].t_s = s[29].t_s;  // repeated timestamp
  const StaticAnalysis r = analyzeStatic(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.rejected_non_finite, 2u);
  EXPECT_EQ(r.samples_used, 98u);
  // The gap, the two steps over the dropped samples and the double step after the repeat.
  EXPECT_EQ(r.timestamp_gaps, 4u);
  EXPECT_EQ(r.timestamp_backsteps, 1u);
  EXPECT_TRUE(r.gyro.mean.allFinite());
}

TEST(AnalysisStatic, RejectsDegenerateInput) {
  EXPECT_FALSE(analyzeStatic({}).ok);
  std::vector<ImuSample> same_time(50);  // all timestamps 0
  const StaticAnalysis r = analyzeStatic(same_time);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("timestamps"), std::string::npos) << r.error;
  std::vector<ImuSample> all_nan(50);
  for (ImuSample& x : all_nan)
    x.gyro_body_rad_s.setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(analyzeStatic(all_nan).ok);
}

}  // namespace
}  // namespace sins::analysis
