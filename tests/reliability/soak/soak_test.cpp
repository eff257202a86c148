// Soak: a long simulated session at 2 kHz through the app's own path, as fast as the machine
// goes: SimulatedDeviceSource (simulator -> firmware frames) -> the source's decoder -> AHRS ->
// dead reckoning. Checks: no sample lost inside the app (device frames sent == samples decoded
// == samples the AHRS took; no CRC error, no lost DATA_CNTR), memory flat (RSS at the end vs.
// after the first tenth), no timing drift between IMU and magnetometer time stamps, and no NaN.
//
// Default: 10 simulated minutes (label soak, run once by CI). The full hour:
//   SINS_SOAK_SECONDS=3600 build/ci/tests/sins_soak_tests
#include <QCoreApplication>
#include <QElapsedTimer>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "core/ahrs/ahrs.hpp"
#include "core/dr/dead_reckoning.hpp"
#include "io/simdev/simulated_device_source.hpp"

namespace {

using namespace sins;

double soakSeconds() {
  const char* env = std::getenv("SINS_SOAK_SECONDS");
  return env != nullptr && std::atof(env) > 0 ? std::atof(env) : 600.0;
}

/// Resident set size of this process, bytes.
long long rssBytes() {
  std::ifstream statm("/proc/self/statm");
  long long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return pages_resident * sysconf(_SC_PAGESIZE);
}

QCoreApplication* coreApp() {
  static int argc = 1;
  static char name[] = "sins_soak_tests";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = new QCoreApplication(argc, argv);
  return app;
}

TEST(Soak, LongSessionAt2kHzLosesNothingKeepsMemoryFlatAndTimingAligned) {
  coreApp();
  const double duration_s = soakSeconds();
  io::SimulatedSourceSettings s;
  s.device.scenario = sim::scenarioDefaults("static");
  s.device.scenario.duration_s = duration_s;
  s.device.device.dec_rate = 0;  // 2000 SPS
  s.device.seed = 11;
  s.device.loop = false;
  s.speed = 0.0;  // as fast as possible
  s.fast_step_s = 0.5;
  io::SimulatedDeviceSource source(s);

  ahrs::Ahrs filter;
  dr::DeadReckoning dead_reckoning;
  std::uint64_t imu = 0, mag = 0, nan_outputs = 0, ahrs_rejected = 0;
  double first_imu_t = NAN, last_imu_t = NAN, first_mag_t = NAN, last_mag_t = NAN;
  double max_imu_step_error_s = 0.0;
  long long rss_early = 0;
  const std::uint64_t expected_imu = static_cast<std::uint64_t>(duration_s * 2000.0) + 1;
  QObject::connect(&source, &io::DataSource::samplesDecoded, [&](const io::SampleBatch& b) {
    std::size_t m = 0;
    for (const ImuSample& sample : b.imu) {
      // Magnetometer samples up to this IMU time go in first, as the worker does.
      for (; m < b.mag.size() && b.mag[m].t_s <= sample.t_s; ++m)
        filter.updateMag(b.mag[m]);
      if (imu > 0)
        max_imu_step_error_s =
            std::max(max_imu_step_error_s, std::abs(sample.t_s - last_imu_t - 1.0 / 2000.0));
      if (imu == 0)
        first_imu_t = sample.t_s;
      last_imu_t = sample.t_s;
      ++imu;
      const ahrs::AhrsOutput out = filter.updateImu(sample);
      if (!out.input_ok)
        ++ahrs_rejected;
      const dr::DeadReckoningOutput nav = dead_reckoning.update(
          sample.t_s, out.C_nav_body, sample.acc_body_m_s2, sample.gyro_body_rad_s);
      if (!out.q_nav_body.coeffs().allFinite() || !nav.pos_nav_m.allFinite())
        ++nan_outputs;
    }
    for (; m < b.mag.size(); ++m)
      filter.updateMag(b.mag[m]);
    for (const MagSample& x : b.mag) {
      if (mag == 0)
        first_mag_t = x.t_s;
      last_mag_t = x.t_s;
      ++mag;
    }
    if (rss_early == 0 && imu >= expected_imu / 10)
      rss_early = rssBytes();
  });

  source.start();
  const auto deadline_ms = static_cast<int>(std::max(120.0, duration_s) * 1000.0);
  QElapsedTimer wall;
  wall.start();
  while (source.state() != io::SourceState::Finished && source.state() != io::SourceState::Error &&
         wall.elapsed() < deadline_ms)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  ASSERT_EQ(source.state(), io::SourceState::Finished) << source.stateReason().toStdString();
  const long long rss_end = rssBytes();

  const io::SimulatedDevice* device = source.device();
  ASSERT_NE(device, nullptr);
  const wire::DecoderCounters c = source.decoderCounters();
  std::printf(
      "soak: %.0f s simulated in %.1f s wall; %llu IMU, %llu mag samples; RSS %.1f -> %.1f MiB;"
      " IMU step error max %.3g s; IMU span %.6f s, mag span %.6f s\n",
      duration_s, wall.elapsed() * 1e-3, static_cast<unsigned long long>(imu),
      static_cast<unsigned long long>(mag), rss_early / 1048576.0, rss_end / 1048576.0,
      max_imu_step_error_s, last_imu_t - first_imu_t, last_mag_t - first_mag_t);

  // Nothing lost inside the app: every frame the device sent is a decoded sample and was fused.
  EXPECT_EQ(imu, expected_imu);
  EXPECT_EQ(imu, device->imuFramesSent());
  EXPECT_EQ(mag, device->magFramesSent());
  EXPECT_EQ(c.imu_samples, imu);
  EXPECT_EQ(c.crc_errors, 0u);
  EXPECT_EQ(c.lost_samples, 0u);
  EXPECT_EQ(c.garbage_bytes, 0u);
  EXPECT_EQ(filter.counters().imu_samples + ahrs_rejected, imu);
  EXPECT_EQ(ahrs_rejected, 0u);
  EXPECT_EQ(nan_outputs, 0u);

  // No drift: IMU steps stay at 500 us (MCU clock, unwrapped), and the magnetometer's time span
  // matches the IMU's to within one magnetometer period at the end of the session.
  EXPECT_LT(max_imu_step_error_s, 1e-6);
  EXPECT_NEAR(last_imu_t - first_imu_t, duration_s, 1e-6);
  const double mag_period_s = 1.0 / s.device.device.mag.rate_hz;
  EXPECT_NEAR(last_mag_t - first_mag_t, last_imu_t - first_imu_t, 1.5 * mag_period_s);

  // Memory flat: the last nine tenths of the session add less than 8 MiB.
  ASSERT_GT(rss_early, 0);
  EXPECT_LT(rss_end - rss_early, 8ll * 1024 * 1024);
}

}  // namespace
