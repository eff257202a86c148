// The host's commands against the firmware: REQUEST_INFO, SET_RATES (applied to the sensors and
// read back), calibration upload with read-back and storage, retries, refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "calibration_store.h"
#include "firmware/fake_board.hpp"

namespace sins::firmware::test {
namespace {

std::vector<std::uint8_t> setRates(std::uint16_t seq, float imu_hz, float mag_hz, std::uint16_t cc,
                                   std::uint8_t wide) {
  sins_wire_set_rates_t r{seq, imu_hz, mag_hz, cc, wide, 0};
  std::vector<std::uint8_t> f(SINS_WIRE_MAX_FRAME);
  f.resize(sins_wire_encode_set_rates(f.data(), f.size(), &r));
  return f;
}

std::vector<std::uint8_t> upload(std::uint16_t seq, const sins_wire_calibration_t& c) {
  std::vector<std::uint8_t> f(SINS_WIRE_MAX_FRAME);
  f.resize(sins_wire_encode_upload_calibration(f.data(), f.size(), seq, &c));
  return f;
}

std::vector<std::uint8_t> simple(std::uint8_t type, std::uint16_t seq) {
  std::vector<std::uint8_t> f(SINS_WIRE_MAX_FRAME);
  f.resize(sins_wire_encode_simple_command(f.data(), f.size(), type, seq));
  return f;
}

sins_wire_calibration_t oddCalibration() {
  // Values with every mantissa bit in use, so a rounding anywhere would show.
  sins_wire_calibration_t c{};
  const float hard[3] = {12.345678f, -3.1415927f, 40.000004f};
  for (int i = 0; i < 3; ++i)
    c.hard_iron_uT[i] = hard[i];
  for (int i = 0; i < 9; ++i)
    c.soft_iron[i] = (i % 4 == 0 ? 1.0f : 0.0f) + 0.0123457f * static_cast<float>(i - 4);
  return c;
}

struct Fixture : ::testing::Test {
  void SetUp() override {
    b.start();
    b.run(10000);
    b.received();
  }
  std::vector<wire::Event> command(const std::vector<std::uint8_t>& frame) {
    b.send(frame.data(), frame.size());
    b.run(5000);
    return b.received();
  }
  FakeBoard b;
};

using FirmwareCommands = Fixture;

TEST_F(FirmwareCommands, RequestInfoIsAckedThenAnswered) {
  const auto events = command(simple(SINS_WIRE_TYPE_REQUEST_INFO, 41));
  const auto acks = FakeBoard::only<wire::AckEvent>(events);
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.seq, 41);
  EXPECT_EQ(acks[0].ack.cmd_type, SINS_WIRE_TYPE_REQUEST_INFO);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_OK);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].info.request_seq, 41);
}

TEST_F(FirmwareCommands, SetRatesReachesTheSensorRegistersAndTheStream) {
  auto events = command(setRates(5, 200.0f, 150.0f, 100, 1));
  auto acks = FakeBoard::only<wire::AckEvent>(events);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_OK);
  EXPECT_EQ(adis16470_model_register(&b.board.imu, ADIS16470_REG_DEC_RATE), 9);  // 2000/10
  EXPECT_TRUE(adis16470_model_register(&b.board.imu, ADIS16470_REG_MSC_CTRL) &
              ADIS16470_MSC_BURST32);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_EQ(rm3100_model_cycle_count(&b.board.mag, axis), 100);
  EXPECT_EQ(b.board.mag.regs[RM3100_REG_TMRC], 0x94);
  events = command(simple(SINS_WIRE_TYPE_REQUEST_INFO, 6));
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(events);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_FLOAT_EQ(info[0].info.imu_rate_hz, 200.0f);
  EXPECT_FLOAT_EQ(info[0].info.mag_rate_hz, 150.0f);
  EXPECT_EQ(info[0].info.flags & SINS_WIRE_INFO_FLAG_IMU32, SINS_WIRE_INFO_FLAG_IMU32);
  EXPECT_FLOAT_EQ(info[0].info.mag_lsb_per_uT, 38.0f);
  b.run(1000000);
  events = b.received();
  const auto imu = FakeBoard::only<wire::ImuEvent>(events);
  EXPECT_NEAR(static_cast<double>(imu.size()), 200.0, 2.0);
  ASSERT_FALSE(imu.empty());
  EXPECT_TRUE(imu.back().burst.wide32);
  EXPECT_NEAR(static_cast<double>(FakeBoard::only<wire::MagEvent>(events).size()), 150.0, 2.0);
  EXPECT_EQ(b.decoder.counters().lost_samples, 0u);
}

TEST_F(FirmwareCommands, OutOfRangeSettingsAreRefusedWithTheField) {
  struct Case {
    float imu, mag;
    std::uint16_t cc;
    std::uint8_t wide;
    std::uint16_t detail;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Case cases[] = {{0.0f, 100, 200, 0, 1},   {2500.0f, 100, 200, 0, 1},
                        {nan, 100, 200, 0, 1},    {200.0f, -1, 200, 0, 2},
                        {200.0f, 100, 250, 0, 3}, {200.0f, 100, 200, 2, 4}};
  std::uint16_t seq = 100;
  for (const Case& c : cases) {
    const auto acks =
        FakeBoard::only<wire::AckEvent>(command(setRates(++seq, c.imu, c.mag, c.cc, c.wide)));
    ASSERT_EQ(acks.size(), 1u);
    EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_BAD_ARGUMENT) << seq;
    EXPECT_EQ(acks[0].ack.detail, c.detail) << seq;
  }
  EXPECT_EQ(adis16470_model_register(&b.board.imu, ADIS16470_REG_DEC_RATE), 0);  // unchanged
}

TEST_F(FirmwareCommands, ASettingTheSensorDoesNotTakeIsADeviceErrorNamingTheRegister) {
  b.board.mag.ignore_writes_to = RM3100_REG_TMRC;
  auto events = command(setRates(7, 1000.0f, 300.0f, 50, 0));
  const auto acks = FakeBoard::only<wire::AckEvent>(events);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_DEVICE_ERROR);
  EXPECT_EQ(acks[0].ack.detail, RM3100_REG_TMRC);
  const auto info =
      FakeBoard::only<wire::DeviceInfoEvent>(command(simple(SINS_WIRE_TYPE_REQUEST_INFO, 8)));
  ASSERT_EQ(info.size(), 1u);
  EXPECT_TRUE(info[0].info.flags & SINS_WIRE_INFO_FLAG_CONFIG_ERROR);
}

TEST_F(FirmwareCommands, CalibrationUploadIsStoredAndReadsBackBitForBit) {
  const sins_wire_calibration_t sent = oddCalibration();
  auto acks = FakeBoard::only<wire::AckEvent>(command(upload(9, sent)));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_OK);
  const auto events = command(simple(SINS_WIRE_TYPE_READ_CALIBRATION, 10));
  const auto cal = FakeBoard::only<wire::CalibrationEvent>(events);
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_EQ(cal[0].request_seq, 10);
  EXPECT_EQ(cal[0].status, SINS_WIRE_CAL_VALID);
  EXPECT_EQ(std::memcmp(&cal[0].calibration, &sent, sizeof sent), 0);
  EXPECT_EQ(b.flash.size(), SINS_FW_CAL_RECORD_SIZE);

  // A restart (same flash) finds it again and says so.
  b.fw = sins_fw_t{};
  b.start();
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(b.received());
  ASSERT_EQ(info.size(), 1u);
  EXPECT_TRUE(info[0].info.flags & SINS_WIRE_INFO_FLAG_CALIBRATED);
  const auto again =
      FakeBoard::only<wire::CalibrationEvent>(command(simple(SINS_WIRE_TYPE_READ_CALIBRATION, 11)));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(std::memcmp(&again[0].calibration, &sent, sizeof sent), 0);
}

TEST_F(FirmwareCommands, WithoutAStoredCalibrationTheReplyIsIdentityMarkedNone) {
  const auto cal =
      FakeBoard::only<wire::CalibrationEvent>(command(simple(SINS_WIRE_TYPE_READ_CALIBRATION, 3)));
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_EQ(cal[0].status, SINS_WIRE_CAL_NONE);
  EXPECT_EQ(cal[0].calibration.soft_iron[0], 1.0f);
  EXPECT_EQ(cal[0].calibration.soft_iron[1], 0.0f);
}

TEST_F(FirmwareCommands, ACorruptStoredRecordIsNotTakenForACalibration) {
  ASSERT_EQ(FakeBoard::only<wire::AckEvent>(command(upload(9, oddCalibration())))[0].ack.status,
            SINS_WIRE_STATUS_OK);
  b.flash[20] ^= 0x01;  // one bit of a float flipped in flash
  b.fw = sins_fw_t{};
  b.start();
  const auto info = FakeBoard::only<wire::DeviceInfoEvent>(b.received());
  ASSERT_EQ(info.size(), 1u);
  EXPECT_FALSE(info[0].info.flags & SINS_WIRE_INFO_FLAG_CALIBRATED);
}

TEST_F(FirmwareCommands, AStorageFailureIsANakAndNothingChanges) {
  b.flash_broken = true;
  const auto acks = FakeBoard::only<wire::AckEvent>(command(upload(12, oddCalibration())));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_STORAGE_ERROR);
  const auto cal =
      FakeBoard::only<wire::CalibrationEvent>(command(simple(SINS_WIRE_TYPE_READ_CALIBRATION, 13)));
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_EQ(cal[0].status, SINS_WIRE_CAL_NONE);
}

TEST_F(FirmwareCommands, ANonFiniteCalibrationIsRefusedWithTheField) {
  sins_wire_calibration_t c = oddCalibration();
  c.soft_iron[4] = std::numeric_limits<float>::infinity();
  const auto acks = FakeBoard::only<wire::AckEvent>(command(upload(14, c)));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_BAD_ARGUMENT);
  EXPECT_EQ(acks[0].ack.detail, 8);  // 3 hard iron + soft_iron[4], counted from 1
  EXPECT_TRUE(b.flash.empty());
}

TEST_F(FirmwareCommands, ARetriedCommandIsAnsweredAgainButAppliedOnce) {
  const auto frame = upload(20, oddCalibration());
  b.send(frame.data(), frame.size());
  b.send(frame.data(), frame.size());
  b.run(5000);
  const auto acks = FakeBoard::only<wire::AckEvent>(b.received());
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].ack.seq, 20);
  EXPECT_EQ(acks[1].ack.status, SINS_WIRE_STATUS_OK);
  EXPECT_EQ(b.fw.stats.commands, 2u);
  EXPECT_EQ(b.store_calls, 1);  // written to flash once
}

TEST_F(FirmwareCommands, DamagedCommandsAreCountedAndIgnored) {
  auto frame = simple(SINS_WIRE_TYPE_REQUEST_INFO, 1);
  frame[6] ^= 0xFF;
  const auto events = command(frame);
  EXPECT_TRUE(FakeBoard::only<wire::AckEvent>(events).empty());
  EXPECT_EQ(b.fw.stats.rx_crc_errors, 1u);
}

}  // namespace
}  // namespace sins::firmware::test
