// Statistical checks of the simulated sensors against their configured figures: Allan deviation
// of the static gyro and accelerometer (white noise at τ = 1 s, bias instability at the
// minimum), magnetometer noise and mean field, turn-on error spread.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sim/simulator.hpp"

namespace sins::sim {
namespace {

// Overlapping Allan deviation of a rate series sampled every tau0_s, at cluster size m.
double overlappingAdev(const std::vector<double>& rate, double tau0_s, std::size_t m) {
  std::vector<double> theta(rate.size() + 1, 0.0);
  for (std::size_t i = 0; i < rate.size(); ++i)
    theta[i + 1] = theta[i] + rate[i] * tau0_s;
  const std::size_t n = theta.size();
  if (n <= 2 * m)
    return NAN;
  double sum = 0.0;
  for (std::size_t k = 0; k + 2 * m < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  const double tau = static_cast<double>(m) * tau0_s;
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(n - 2 * m)));
}

struct AllanFigures {
  double at_1s = 0.0;    ///< mean over axes of ADEV(τ = 1 s)
  double minimum = 0.0;  ///< mean over axes of min ADEV over τ in [1 s, tau_max_s]
};

AllanFigures allanOfAxes(const std::vector<std::vector<double>>& axes, double fs,
                         double tau_max_s) {
  AllanFigures f;
  for (const auto& series : axes) {
    f.at_1s += overlappingAdev(series, 1.0 / fs, static_cast<std::size_t>(fs)) / 3.0;
    double minimum = INFINITY;
    for (double tau = 1.0; tau <= tau_max_s; tau *= 1.25)
      minimum = std::min(minimum, overlappingAdev(series, 1.0 / fs, std::lround(tau * fs)));
    f.minimum += minimum / 3.0;
  }
  return f;
}

// A long static run with nothing but the stochastic errors of interest.
DeviceConfig staticStatsDevice(std::uint16_t dec_rate) {
  DeviceConfig d;
  d.dec_rate = dec_rate;
  d.burst32 = true;  // 16-bit words add 0.1 °/s quantisation noise (see the 16-bit test)
  d.mag.rate_hz = 1.0;
  return d;
}

ScenarioConfig staticFor(double duration_s) {
  ScenarioConfig s = scenarioDefaults("static");
  s.duration_s = duration_s;
  return s;
}

TEST(SimNoise, GyroAllanMatchesArwAndBiasInstability) {
  const DeviceConfig dev = staticStatsDevice(9);  // 200 Hz
  Simulator sim(staticFor(3000.0), dev, 42);
  ASSERT_TRUE(sim.ok()) << sim.error();
  std::vector<std::vector<double>> gyro_deg_h(3);
  Event ev;
  while (sim.next(ev))
    if (ev.kind == Event::Kind::Imu)
      for (int i = 0; i < 3; ++i)
        gyro_deg_h[static_cast<std::size_t>(i)].push_back(ev.imu.si.gyro_body_rad_s[i] * kRadToDeg *
                                                          3600.0);
  const AllanFigures f = allanOfAxes(gyro_deg_h, dev.imuRateHz(), 150.0);
  const double arw_at_1s_deg_h = dev.gyro.arw_deg_rt_h * 60.0;  // N °/h·√s at τ = 1 s
  std::printf("gyro: ADEV(1 s) = %.2f °/h (ARW %.2f), min ADEV = %.2f °/h (B %.1f)\n", f.at_1s,
              arw_at_1s_deg_h, f.minimum, dev.gyro.bias_instability_deg_h);
  EXPECT_NEAR(f.at_1s / arw_at_1s_deg_h, 1.0, 0.10);
  EXPECT_NEAR(f.minimum / dev.gyro.bias_instability_deg_h, 1.0, 0.25);
}

TEST(SimNoise, AccelAllanMatchesDensityAndBiasInstability) {
  const DeviceConfig dev = staticStatsDevice(19);  // 100 Hz keeps the long run quick
  Simulator sim(staticFor(6000.0), dev, 43);
  ASSERT_TRUE(sim.ok()) << sim.error();
  std::vector<std::vector<double>> acc_ug(3);
  Event ev;
  while (sim.next(ev))
    if (ev.kind == Event::Kind::Imu)
      for (int i = 0; i < 3; ++i)
        acc_ug[static_cast<std::size_t>(i)].push_back(ev.imu.si.acc_body_m_s2[i] /
                                                      kStandardGravity_m_s2 * 1e6);
  const AllanFigures f = allanOfAxes(acc_ug, dev.imuRateHz(), 400.0);
  std::printf("accel: ADEV(1 s) = %.1f µg (N %.1f), min ADEV = %.2f µg (B %.1f)\n", f.at_1s,
              dev.accel.noise_density_ug_rt_hz, f.minimum, dev.accel.bias_instability_ug);
  EXPECT_NEAR(f.at_1s / dev.accel.noise_density_ug_rt_hz, 1.0, 0.10);
  EXPECT_NEAR(f.minimum / dev.accel.bias_instability_ug, 1.0, 0.25);
}

TEST(SimNoise, SixteenBitQuantisationAddsLsbNoise) {
  DeviceConfig dev = staticStatsDevice(9);
  dev.burst32 = false;
  dev.gyro.bias_instability_deg_h = 0.0;
  const Recording rec = simulate(staticFor(100.0), dev, 5);
  ASSERT_TRUE(rec.ok) << rec.error;
  // Every sample is a whole number of 0.1 °/s; the spread is sqrt(σ² + LSB²/12).
  double sum2 = 0.0, mean = 0.0;
  for (const auto& s : rec.imu)
    mean += s.gyro_body_rad_s.x() / static_cast<double>(rec.imu.size());
  for (const auto& s : rec.imu) {
    const double lsb = s.gyro_body_rad_s.x() * kRadToDeg / 0.1;
    EXPECT_NEAR(lsb, std::round(lsb), 1e-9);
    sum2 += std::pow(s.gyro_body_rad_s.x() - mean, 2);
  }
  const double sd_deg_s = std::sqrt(sum2 / static_cast<double>(rec.imu.size())) * kRadToDeg;
  const double sigma = dev.gyro.arw_deg_rt_h / 60.0 * std::sqrt(dev.imuRateHz());
  const double expected = std::sqrt(sigma * sigma + 0.01 / 12.0);
  std::printf("gyro 16-bit: sample σ = %.4f °/s (white %.4f, with quantisation %.4f)\n", sd_deg_s,
              sigma, expected);
  EXPECT_NEAR(sd_deg_s / expected, 1.0, 0.05);
}

TEST(SimNoise, MagCountsOverGainGiveConfiguredFieldAndNoise) {
  DeviceConfig dev;
  const ScenarioConfig sc = staticFor(30.0);
  Simulator sim(sc, dev, 7);
  ASSERT_TRUE(sim.ok()) << sim.error();
  const MagRealisation& m = sim.errors().mag;
  const Eigen::Vector3d expected =
      m.soft_iron * (m.R_mag_body * sim.errors().field_world_uT) + m.hard_iron_uT;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  int n = 0;
  Event ev;
  while (sim.next(ev)) {
    if (ev.kind != Event::Kind::Mag)
      continue;
    const rm3100::Counts& c = ev.mag.raw.counts;
    EXPECT_EQ(c.cycle_count, 200);
    const Eigen::Vector3d uT = Eigen::Vector3d(c.x, c.y, c.z) / 75.0;  // gain at CC 200
    EXPECT_EQ(uT, ev.mag.si.mag_sensor_uT);
    sum += uT;
    sum2 += (uT - expected).cwiseAbs2();
    ++n;
  }
  ASSERT_EQ(n, 3001);
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d rms_nT = (sum2 / n).cwiseSqrt() * 1e3;
  std::printf("mag: mean error %.2f nT, noise RMS %.2f %.2f %.2f nT (configured %.1f)\n",
              (mean - expected).norm() * 1e3, rms_nT.x(), rms_nT.y(), rms_nT.z(),
              dev.mag.noise_rms_nT);
  EXPECT_LT((mean - expected).norm(), 0.002);  // 2 nT: σ/√n plus LSB rounding
  // 15 nT noise plus 1/75 µT quantisation (3.8 nT RMS) ≈ 15.5 nT.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(rms_nT[i] / std::hypot(15.0, 1e3 / 75.0 / std::sqrt(12.0)), 1.0, 0.08);
}

TEST(SimNoise, IdealMagIsFieldWithinHalfAnLsb) {
  ScenarioConfig sc = scenarioDefaults("calibration-tumble");
  sc.duration_s = 20.0;
  const Recording rec = simulate(sc, DeviceConfig::ideal(), 1);
  ASSERT_TRUE(rec.ok) << rec.error;
  ASSERT_EQ(rec.mag.size(), rec.mag_field_body_uT.size());
  for (std::size_t i = 0; i < rec.mag.size(); ++i)
    ASSERT_LE((rec.mag[i].mag_sensor_uT - rec.mag_field_body_uT[i]).cwiseAbs().maxCoeff(),
              0.5 / 150.0 + 1e-12);
}

TEST(SimNoise, TurnOnErrorsSpreadAsConfigured) {
  const DeviceConfig dev;
  double gyro_var = 0.0, accel_var = 0.0, scale_var = 0.0;
  const int runs = 300;
  for (int seed = 0; seed < runs; ++seed) {
    Simulator sim(staticFor(1.0), dev, static_cast<std::uint64_t>(seed));
    const RealisedErrors& e = sim.errors();
    gyro_var += e.gyro.turn_on_bias.squaredNorm() / (3.0 * runs);
    accel_var += e.accel.turn_on_bias.squaredNorm() / (3.0 * runs);
    scale_var += (e.gyro.scale_cross.diagonal().array() - 1.0).square().sum() / (3.0 * runs);
  }
  EXPECT_NEAR(std::sqrt(gyro_var) * kRadToDeg / dev.gyro.turn_on_bias_deg_s, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(accel_var) / kStandardGravity_m_s2 * 1e3 / dev.accel.turn_on_bias_mg, 1.0,
              0.1);
  EXPECT_NEAR(std::sqrt(scale_var) * 1e6 / dev.gyro.scale_error_ppm, 1.0, 0.1);
}

TEST(SimNoise, RealisedErrorsAreTheOnesApplied) {
  DeviceConfig dev;
  dev.burst32 = true;
  dev.gyro.arw_deg_rt_h = 0.0;
  dev.gyro.bias_instability_deg_h = 0.0;
  dev.accel.noise_density_ug_rt_hz = 0.0;
  dev.accel.bias_instability_ug = 0.0;
  const Recording rec = simulate(staticFor(1.0), dev, 11);
  ASSERT_TRUE(rec.ok) << rec.error;
  const Eigen::Vector3d f_true(0.0, 0.0, kStandardGravity_m_s2);
  const Eigen::Vector3d acc_expected =
      rec.errors.accel.scale_cross * f_true + rec.errors.accel.turn_on_bias;
  for (const auto& s : rec.imu) {
    EXPECT_LT((s.gyro_body_rad_s - rec.errors.gyro.turn_on_bias).norm(), 1e-7);
    EXPECT_LT((s.acc_body_m_s2 - acc_expected).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace sins::sim
