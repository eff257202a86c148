// The firmware's stream as the host decodes it: rates, DATA_CNTR passed through, microsecond
// time stamps of the DR edges, the values in SI units, and what it reports for each fault
// (docs/firmware.md, "Fault reporting").
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/fake_board.hpp"

namespace sins::firmware::test {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

TEST(FirmwareStream, StreamsIMU16At2000HzAndMagAt75HzWithConsecutiveCounters) {
  FakeBoard b;
  b.motion.gyro32 = {655360 * 30, 0, -655360 * 5};  // 30 and -5 deg/s
  b.start();
  b.received();  // boot DEVICE_INFO
  const std::uint32_t t0 = b.now_us;
  b.run(1000000);
  // SPI stall times make the loop's second a little longer than 1 s of polls.
  const double seconds = (b.now_us - t0) * 1e-6;
  const auto events = b.received();
  const auto imu = FakeBoard::only<wire::ImuEvent>(events);
  const auto mag = FakeBoard::only<wire::MagEvent>(events);
  EXPECT_NEAR(static_cast<double>(imu.size()), 2000.0 * seconds, 1.0);
  EXPECT_NEAR(static_cast<double>(mag.size()), 75.0 * seconds, 1.0);
  for (std::size_t i = 1; i < imu.size(); ++i) {
    ASSERT_EQ(static_cast<std::uint16_t>(imu[i].burst.data_cntr - imu[i - 1].burst.data_cntr), 1);
    ASSERT_EQ(imu[i].t_us - imu[i - 1].t_us, 500u);  // the DR edges, not the poll times
  }
  EXPECT_NEAR(imu.back().sample.gyro_body_rad_s.x(), 30.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(imu.back().sample.gyro_body_rad_s.z(), -5.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(imu.back().sample.acc_body_m_s2.z(), 9.80665, 1e-9);
  EXPECT_NEAR(mag.back().sample.mag_sensor_uT.x(), 20.0, 1.0 / 75);
  EXPECT_NEAR(mag.back().sample.mag_sensor_uT.z(), 40.0, 1.0 / 75);
  EXPECT_EQ(b.decoder.counters().crc_errors, 0u);
  EXPECT_EQ(b.decoder.counters().lost_samples, 0u);
  EXPECT_EQ(b.fw.stats.imu_frames, imu.size());
  EXPECT_EQ(b.fw.stats.missed_samples, 0u);
  EXPECT_EQ(FakeBoard::only<wire::DeviceInfoEvent>(events).size(), 1u);  // once a second
}

TEST(FirmwareStream, BootDeviceInfoDescribesTheSensorsAndTheScales) {
  FakeBoard b;
  b.start();
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(b.received());
  ASSERT_EQ(info.size(), 1u);
  const auto& i = info[0].info;
  EXPECT_EQ(i.request_seq, 0);
  EXPECT_EQ(i.imu_prod_id, 0x4056);
  EXPECT_EQ(i.mag_revid, 0x22);
  EXPECT_EQ(i.device_serial, 0x5155u);
  EXPECT_EQ(i.flags, 0);
  EXPECT_FLOAT_EQ(i.imu_rate_hz, 2000.0f);
  EXPECT_FLOAT_EQ(i.mag_rate_hz, 75.0f);
  EXPECT_FLOAT_EQ(i.gyro_lsb_per_deg_s, 10.0f);
  EXPECT_FLOAT_EQ(i.accel_lsb_per_g, 800.0f);
  EXPECT_FLOAT_EQ(i.mag_lsb_per_uT, 75.0f);
  EXPECT_EQ(i.mag_cycle_count, 200);
}

TEST(FirmwareStream, TheMountingMapTurnsMagCountsIntoTheImuAxes) {
  FakeBoard b;
  b.motion.field_uT = {10.0f, -20.0f, 30.0f};  // in the RM3100's axes
  sins_fw_config_t config;
  sins_fw_default_config(&config);
  config.mag_axes[0] = 2;  // RM3100 turned 90 deg about z and upside down: x = Y, y = -X, z = -Z
  config.mag_axes[1] = -1;
  config.mag_axes[2] = -3;
  b.start(&config);
  b.run(30000);
  const auto mag = FakeBoard::only<wire::MagEvent>(b.received());
  ASSERT_FALSE(mag.empty());
  EXPECT_EQ(mag.back().counts.x, -1500);
  EXPECT_EQ(mag.back().counts.y, -750);
  EXPECT_EQ(mag.back().counts.z, -2250);
}

TEST(FirmwareStream, BurstChecksumErrorsDropTheSampleAndAreCounted) {
  FakeBoard b;
  b.start();
  b.run(100000);
  b.received();
  b.board.imu.corrupt_bursts = 3;
  b.run(100000);
  const auto imu = FakeBoard::only<wire::ImuEvent>(b.received());
  EXPECT_EQ(b.fw.stats.burst_checksum_errors, 3u);
  EXPECT_EQ(b.fw.imu.checksum_errors, 3u);
  // The host sees the gap in DATA_CNTR; nothing wrong was sent.
  EXPECT_EQ(b.decoder.counters().lost_samples, 3u);
  EXPECT_EQ(b.decoder.counters().crc_errors, 0u);
  EXPECT_GE(imu.size(), 195u);
}

TEST(FirmwareStream, SamplesTheLoopDidNotReadInTimeAreCountedAsMissed) {
  FakeBoard b;
  b.start();
  b.run(10000);
  b.received();
  b.advance(2600);  // the loop stalls for 5 sample periods: only the newest burst is read
  b.run(10000);
  b.received();
  EXPECT_EQ(b.fw.stats.missed_samples, 4u);
  EXPECT_EQ(b.decoder.counters().lost_samples, 4u);  // the host sees the same gap
}

TEST(FirmwareStream, DiagStatBitsArePassedThroughAndCounted) {
  FakeBoard b;
  b.start();
  b.board.imu.diag_inject = 0x0020;  // sensor failure
  b.run(10000);
  const auto imu = FakeBoard::only<wire::ImuEvent>(b.received());
  ASSERT_FALSE(imu.empty());
  EXPECT_EQ(imu.back().burst.diag_stat, 0x0020);
  EXPECT_EQ(b.fw.stats.diag_stat_errors, b.fw.stats.imu_frames);
}

TEST(FirmwareStream, AStuckDataReadyIsReportedInDeviceInfoAndClearsWhenItPulsesAgain) {
  FakeBoard b;
  b.start();
  b.run(50000);
  b.received();
  b.board.dr_stuck = 1;
  b.run(300000);
  auto events = b.received();
  auto info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(info.size(), 1u);  // sent at once when the fault appears
  EXPECT_TRUE(info[0].info.flags & SINS_WIRE_INFO_FLAG_IMU_STALLED);
  EXPECT_EQ(b.fw.stats.drdy_timeouts, 1u);
  EXPECT_FALSE(FakeBoard::only<wire::MagEvent>(events).empty());  // the magnetometer goes on
  b.board.dr_stuck = 0;
  b.run(10000);
  events = b.received();
  info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_FALSE(info[0].info.flags & SINS_WIRE_INFO_FLAG_IMU_STALLED);
  EXPECT_FALSE(FakeBoard::only<wire::ImuEvent>(events).empty());
}

TEST(FirmwareStream, AMissingMagnetometerIsReportedAndTheImuStillStreams) {
  FakeBoard b;
  b.board.mag.absent = 1;
  b.start();
  b.run(200000);
  const auto events = b.received();
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].info.flags, SINS_WIRE_INFO_FLAG_MAG_MISSING);
  EXPECT_EQ(info[0].info.mag_revid, 0xFF);
  EXPECT_FLOAT_EQ(info[0].info.mag_rate_hz, 0.0f);
  EXPECT_TRUE(FakeBoard::only<wire::MagEvent>(events).empty());
  EXPECT_GE(FakeBoard::only<wire::ImuEvent>(events).size(), 395u);
  EXPECT_EQ(b.spi_transactions[SINS_FW_SPI_MAG], 1u);  // REVID only: no polling a missing chip
}

TEST(FirmwareStream, AMissingImuIsReportedAndTheMagnetometerStillStreams) {
  FakeBoard b;
  b.board.imu.absent = 1;
  b.start();
  b.run(200000);
  const auto events = b.received();
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].info.flags, SINS_WIRE_INFO_FLAG_IMU_MISSING);
  EXPECT_TRUE(FakeBoard::only<wire::ImuEvent>(events).empty());
  EXPECT_FALSE(FakeBoard::only<wire::MagEvent>(events).empty());
}

TEST(FirmwareStream, ASlowUartDropsWholeFramesOnlyAndCountsThem) {
  FakeBoard b;
  b.start();
  b.uart_capacity = 2;  // 2 bytes per 50 us poll = 40 kB/s, short of the 67 kB/s stream
  b.run(500000);
  b.uart_capacity = 1u << 20;
  b.run(1000);
  b.received();
  EXPECT_GT(b.fw.stats.tx_dropped, 0u);
  EXPECT_EQ(b.decoder.counters().crc_errors, 0u);
  EXPECT_EQ(b.decoder.counters().garbage_bytes, 0u);
  EXPECT_EQ(b.decoder.counters().imu_samples, b.fw.stats.imu_frames);
}

}  // namespace
}  // namespace sins::firmware::test
