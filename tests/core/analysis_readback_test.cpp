// Read-back on a synthetic static capture with the ADIS16470 figures (white noise plus a
// first-order Gauss-Markov bias per axis, generated here, IEEE convention: the Allan floor is
// 0.664 B): the characterisation reads ARW / VRW back within 10 % and B within 25 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/analysis/characterization.hpp"
#include "tests/core/analysis_noise_gen.hpp"

namespace sins::analysis {
namespace {

struct Configured {
  double white;             // N, SI per sqrt(s)
  double bias_instability;  // B, SI
  double correlation_s;     // Gauss-Markov T
};

// ADIS16470 figures: ARW 0.34 deg/sqrt(h), 8 deg/h; VRW 0.037 m/s/sqrt(h), 13 ug. The correlation
// times put each flat minimum where the white noise has fallen well below it and the record still
// holds > 20 clusters.
const Configured kGyro{0.34 * kDegToRad / 60.0, 8.0 * kDegToRad / 3600.0, 60.0};
const Configured kAcc{0.037 / 60.0, 13e-6 * kStandardGravity_m_s2, 250.0};

std::vector<ImuSample> staticCapture(double rate_hz, double duration_s) {
  const auto n = static_cast<std::size_t>(rate_hz * duration_s);
  const double period = 1.0 / rate_hz;
  std::array<std::vector<double>, 6> axes;
  for (int i = 0; i < 6; ++i) {
    const Configured& c = i < 3 ? kGyro : kAcc;
    testing::NoiseModel model;
    model.white_per_sqrt_s = c.white;
    model.markov_std = testing::markovStdForBiasInstability(c.bias_instability);
    model.markov_correlation_s = c.correlation_s;
    model.offset = i == 5 ? -kStandardGravity_m_s2 : 0.01 * (i + 1);
    axes[static_cast<std::size_t>(i)] = testing::generateRate(model, n, period, 2024u + i);
  }
  std::vector<ImuSample> samples(n);
  for (std::size_t k = 0; k < n; ++k) {
    samples[k].t_s = 100.0 + static_cast<double>(k) * period;
    samples[k].temperature_c = 31.0;
    for (int i = 0; i < 3; ++i) {
      samples[k].gyro_body_rad_s[i] = axes[static_cast<std::size_t>(i)][k];
      samples[k].acc_body_m_s2[i] = axes[static_cast<std::size_t>(i + 3)][k];
    }
  }
  return samples;
}

TEST(AnalysisReadback, StaticCaptureGivesBackConfiguredNoise) {
  const std::vector<ImuSample> samples = staticCapture(50.0, 4.0 * 3600.0);
  const Characterization c = characterize(samples);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_NEAR(c.static_analysis.sample_rate_hz, 50.0, 1e-6);
  EXPECT_TRUE(c.static_analysis.temperature.present);
  EXPECT_NEAR(c.static_analysis.acc.mean.z(), -kStandardGravity_m_s2, 1e-3);

  for (const AxisCharacterization& a : c.axes) {
    const Configured& cfg = a.gyro ? kGyro : kAcc;
    ASSERT_TRUE(a.noise.white.valid) << a.name << ": " << a.noise.white.note;
    ASSERT_TRUE(a.noise.bias_instability.valid) << a.name << ": " << a.noise.bias_instability.note;
    const double white_ratio = a.noise.white.value / cfg.white;
    const double bias_ratio = a.noise.bias_instability.value / cfg.bias_instability;
    std::printf("[readback] %s  N %.4f x configured  B %.4f x configured (tau %.0f s)\n",
                a.name.c_str(), white_ratio, bias_ratio, a.noise.bias_instability.tau_s);
    EXPECT_NEAR(white_ratio, 1.0, 0.10) << a.name;
    EXPECT_NEAR(bias_ratio, 1.0, 0.25) << a.name;
  }
  // The same figures in the tuning file and in the datasheet units.
  EXPECT_NEAR(c.tuning.gyro_arw_rad_sqrt_s / kGyro.white, 1.0, 0.10);
  EXPECT_NEAR(c.tuning.gyro_noise_density_rad_s_sqrt_hz,
              std::sqrt(2.0) * c.tuning.gyro_arw_rad_sqrt_s, 1e-15);
  EXPECT_NEAR(c.tuning.acc_vrw_m_s_sqrt_s / kAcc.white, 1.0, 0.10);
  EXPECT_NEAR(c.tuning.gyro_bias_instability_rad_s / kGyro.bias_instability, 1.0, 0.25);
  EXPECT_NEAR(c.tuning.acc_bias_instability_m_s2 / kAcc.bias_instability, 1.0, 0.25);
  ASSERT_EQ(c.datasheet.size(), std::size_t(kDatasheetRowCount));
  EXPECT_NEAR(c.datasheet[kRowGyroArw].measured, 0.34, 0.034);  // ARW, deg/sqrt(h)
  EXPECT_NEAR(c.datasheet[kRowGyroNoiseDensity].measured, 0.34 / 60.0 * std::sqrt(2.0), 0.0008);
  EXPECT_NEAR(c.datasheet[kRowGyroBiasFloor].measured, 0.664 * 8.0, 0.664 * 2.0);   // deg/h
  EXPECT_NEAR(c.datasheet[kRowGyroBiasIeee].measured, 8.0, 2.0);                    // B, deg/h
  EXPECT_NEAR(c.datasheet[kRowAccVrw].measured, 0.037, 0.0037);                     // m/s/sqrt(h)
  EXPECT_NEAR(c.datasheet[kRowAccBiasFloor].measured, 0.664 * 13.0, 0.664 * 3.25);  // ug
  EXPECT_NEAR(c.datasheet[kRowAccBiasIeee].measured, 13.0, 3.25);                   // B, ug
  for (const DatasheetRow& row : c.datasheet)
    std::printf("[datasheet] %-28s %10.4g %-15s datasheet %8.4g  ratio %.3f  %s\n",
                row.quantity.c_str(), row.measured, row.unit.c_str(), row.datasheet, row.ratio,
                row.note.c_str());
}

// Both bias conventions: B is the Allan minimum (the curve point at B's tau) / 0.664, per axis and
// in the table, where the IEEE row's datasheet value is the datasheet floor / 0.664.
TEST(AnalysisReadback, BiasInstabilityIsTheAllanMinimumOver0664) {
  const Characterization c = characterize(staticCapture(50.0, 1800.0));
  ASSERT_TRUE(c.ok) << c.error;
  for (const AxisCharacterization& a : c.axes) {
    const NoiseCoefficient& b = a.noise.bias_instability;
    ASSERT_TRUE(b.valid) << a.name;
    const AllanPoint* at_tau = nullptr;
    for (const AllanPoint& p : a.allan.points)
      if (p.tau_s == b.tau_s)
        at_tau = &p;
    ASSERT_NE(at_tau, nullptr) << a.name;
    EXPECT_DOUBLE_EQ(b.value, at_tau->adev / 0.664) << a.name;
    // It is the minimum of the falling part: every shorter tau lies above it.
    for (const AllanPoint& p : a.allan.points) {
      if (p.tau_s < b.tau_s) {
        EXPECT_GT(p.adev, at_tau->adev) << a.name << " tau " << p.tau_s;
      }
    }
  }
  for (const auto& [floor_row, ieee_row] : {std::pair{kRowGyroBiasFloor, kRowGyroBiasIeee},
                                            std::pair{kRowAccBiasFloor, kRowAccBiasIeee}}) {
    const DatasheetRow& f = c.datasheet[std::size_t(floor_row)];
    const DatasheetRow& i = c.datasheet[std::size_t(ieee_row)];
    EXPECT_NEAR(i.measured, f.measured / 0.664, 1e-12 * f.measured);
    EXPECT_NEAR(i.datasheet, f.datasheet / 0.664, 1e-12 * f.datasheet);
    EXPECT_NEAR(i.ratio, f.ratio, 1e-12);
  }
  EXPECT_NEAR(c.datasheet[kRowGyroBiasIeee].datasheet, 8.0 / 0.664, 1e-12);
  EXPECT_NEAR(c.datasheet[kRowAccBiasIeee].datasheet, 13.0 / 0.664, 1e-12);
}

TEST(AnalysisReadback, ShortRecordHasNoRateRandomWalk) {
  // 10 min: the gyro minimum (~110 s) is barely inside and no +1/2 region follows.
  const Characterization c = characterize(staticCapture(50.0, 600.0));
  ASSERT_TRUE(c.ok) << c.error;
  for (const AxisCharacterization& a : c.axes)
    EXPECT_FALSE(a.noise.rate_random_walk.valid) << a.name;
  EXPECT_TRUE(std::isnan(c.tuning.gyro_rate_random_walk_rad_s_sqrt_s));
}

TEST(AnalysisReadback, RateRandomWalkIsReadAtThreeSeconds) {
  // White noise plus a strong rate random walk: the minimum is near 1 s and the +1/2 slope spans
  // two decades after it (ten seeds read K back within 7 %).
  testing::NoiseModel model;
  model.white_per_sqrt_s = 1e-3;
  model.random_walk_per_s_sqrt_s = 2e-3;
  const double period = 0.02;
  const std::vector<double> x = testing::generateRate(model, 200000, period, 77);
  const NoiseReadOff r = readOffNoise(overlappingAllanDeviation(x, period));
  ASSERT_TRUE(r.rate_random_walk.valid) << r.rate_random_walk.note;
  EXPECT_NEAR(r.rate_random_walk.value / model.random_walk_per_s_sqrt_s, 1.0, 0.15);
  EXPECT_GE(r.rate_random_walk.points_used, 5u);
  EXPECT_NEAR(r.white.value / model.white_per_sqrt_s, 1.0, 0.1);
  std::printf("[readback] RRW %.3f x configured, N %.4f x configured\n",
              r.rate_random_walk.value / model.random_walk_per_s_sqrt_s,
              r.white.value / model.white_per_sqrt_s);
}

TEST(AnalysisReadback, ProgressCoversAllAxesAndCanStop) {
  const std::vector<ImuSample> samples = staticCapture(50.0, 120.0);
  CharacterizationOptions options;
  double last = 0.0;
  options.allan.progress = [&last](double f) {
    EXPECT_GE(f, last);
    last = f;
    return true;
  };
  ASSERT_TRUE(characterize(samples, options).ok);
  EXPECT_DOUBLE_EQ(last, 1.0);

  options.allan.progress = [](double f) { return f < 0.5; };
  const Characterization stopped = characterize(samples, options);
  EXPECT_FALSE(stopped.ok);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_NE(stopped.error.find("stopped"), std::string::npos) << stopped.error;
}

TEST(AnalysisReadback, RejectsTooFewSamples) {
  std::vector<ImuSample> few(5);
  const Characterization c = characterize(few);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.error.find("at least 10"), std::string::npos) << c.error;
}

}  // namespace
}  // namespace sins::analysis
