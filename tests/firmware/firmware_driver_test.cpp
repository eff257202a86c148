// The ADIS16470 and RM3100 drivers against the register-level models: identification, every
// configuration register read back over SPI, the burst in both widths with its checksum, the
// 24-bit results.
#include <gtest/gtest.h>

#include "firmware/fake_board.hpp"

namespace sins::firmware::test {
namespace {

TEST(FirmwareAdis16470, FindsTheChipAfterASoftwareReset) {
  FakeBoard b;
  adis16470_t imu;
  EXPECT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
  EXPECT_EQ(imu.prod_id, 0x4056);
  EXPECT_EQ(b.board.imu.resets, 1u);
  EXPECT_GE(b.now_us, 1000u + ADIS16470_RESET_US);  // waited the reset time
}

TEST(FirmwareAdis16470, EveryConfigurationRegisterReadsBackOverSpi) {
  FakeBoard b;
  adis16470_t imu;
  ASSERT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
  ASSERT_EQ(adis16470_configure(&imu, 9, 1, 3), ADIS16470_OK);
  // Through the SPI protocol (not the model's memory), as a user would check a board.
  EXPECT_EQ(adis16470_read_register(&imu, ADIS16470_REG_DEC_RATE), 9);
  EXPECT_EQ(adis16470_read_register(&imu, ADIS16470_REG_FILT_CTRL), 3);
  EXPECT_EQ(adis16470_read_register(&imu, ADIS16470_REG_MSC_CTRL),
            ADIS16470_MSC_CTRL_DEFAULT | ADIS16470_MSC_BURST32);
  EXPECT_EQ(adis16470_model_register(&b.board.imu, ADIS16470_REG_DEC_RATE), 9);
}

TEST(FirmwareAdis16470, ARegisterThatDoesNotTakeTheWriteIsReportedByAddress) {
  for (const std::uint8_t reg :
       {ADIS16470_REG_DEC_RATE, ADIS16470_REG_FILT_CTRL, ADIS16470_REG_MSC_CTRL}) {
    FakeBoard b;
    adis16470_t imu;
    ASSERT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
    b.board.imu.ignore_writes_to = reg;
    EXPECT_EQ(adis16470_configure(&imu, 1, 1, 2), ADIS16470_READBACK_ERROR);
    EXPECT_EQ(imu.failed_register, reg);
  }
}

TEST(FirmwareAdis16470, AMissingChipIsNotFound) {
  FakeBoard b;
  b.board.imu.absent = 1;
  adis16470_t imu;
  EXPECT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_NOT_FOUND);
  EXPECT_EQ(imu.prod_id, 0xFFFF);
}

TEST(FirmwareAdis16470, BurstsCarryTheSampleInBothWidths) {
  for (const int wide : {0, 1}) {
    FakeBoard b;
    b.motion.gyro32 = {655360 * 10 + 12345, -655360 * 3, 655360 / 2};
    b.motion.accel32 = {-52428800 / 4, 52428800 / 8 + 777, 52428800};
    adis16470_t imu;
    ASSERT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
    ASSERT_EQ(adis16470_configure(&imu, 0, wide, 0), ADIS16470_OK);
    b.advance(500);
    sins_wire_imu_t first{}, s{};
    ASSERT_EQ(adis16470_read_burst(&imu, &first), ADIS16470_OK);
    b.advance(1000);  // two more internal samples
    ASSERT_EQ(adis16470_read_burst(&imu, &s), ADIS16470_OK);
    for (int i = 0; i < 3; ++i) {
      // 16-bit words are the upper half of the 32-bit value (the chip's OUT register).
      EXPECT_EQ(s.gyro[i], wide ? b.motion.gyro32[i] : (b.motion.gyro32[i] >> 16)) << i;
      EXPECT_EQ(s.accel[i], wide ? b.motion.accel32[i] : (b.motion.accel32[i] >> 16)) << i;
    }
    EXPECT_EQ(s.temp_out, 50);
    EXPECT_EQ(static_cast<std::uint16_t>(s.data_cntr - first.data_cntr), 2);
    EXPECT_EQ(s.diag_stat, 0);
  }
}

TEST(FirmwareAdis16470, ABurstWithAWrongChecksumIsRejectedAndCounted) {
  FakeBoard b;
  adis16470_t imu;
  ASSERT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
  ASSERT_EQ(adis16470_configure(&imu, 0, 0, 0), ADIS16470_OK);
  b.advance(500);
  b.board.imu.corrupt_bursts = 1;
  sins_wire_imu_t s{};
  EXPECT_EQ(adis16470_read_burst(&imu, &s), ADIS16470_CHECKSUM_ERROR);
  EXPECT_EQ(adis16470_read_burst(&imu, &s), ADIS16470_OK);
  EXPECT_EQ(imu.checksum_errors, 1u);
}

TEST(FirmwareAdis16470, DecimationAveragesTheInternalSamples) {
  FakeBoard b;
  adis16470_t imu;
  ASSERT_EQ(adis16470_init(&imu, &b.hal), ADIS16470_OK);
  ASSERT_EQ(adis16470_configure(&imu, 3, 1, 0), ADIS16470_OK);  // 500 Hz
  const std::uint32_t edges_before = b.board.dr_edges;
  b.advance(4000);  // 8 internal samples = 2 output samples
  EXPECT_EQ(b.board.dr_edges - edges_before, 2u);
}

TEST(FirmwareRm3100, ConfiguresContinuousModeAndReadsEveryRegisterBack) {
  FakeBoard b;
  rm3100_t mag;
  ASSERT_EQ(rm3100_init(&mag, &b.hal), RM3100_OK);
  EXPECT_EQ(mag.revid, 0x22);
  ASSERT_EQ(rm3100_configure(&mag, 400, 0x94), RM3100_OK);
  std::uint8_t regs[8] = {};
  rm3100_read_registers(&mag, RM3100_REG_CCX, regs, 6);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_EQ((regs[2 * axis] << 8) | regs[2 * axis + 1], 400) << axis;
  rm3100_read_registers(&mag, RM3100_REG_TMRC, regs, 1);
  EXPECT_EQ(regs[0], 0x94);
  rm3100_read_registers(&mag, RM3100_REG_CMM, regs, 1);
  EXPECT_EQ(regs[0], RM3100_CMM_CONTINUOUS_XYZ);
}

TEST(FirmwareRm3100, ARegisterThatDoesNotTakeTheWriteIsReportedByAddress) {
  for (const std::uint8_t reg : {0x04, 0x07, 0x09, 0x0B, 0x01}) {
    FakeBoard b;
    b.board.mag.ignore_writes_to = reg;
    rm3100_t mag;
    ASSERT_EQ(rm3100_init(&mag, &b.hal), RM3100_OK);
    // 400 = 0x0190 differs from the power-on 200 = 0x00C8 in both bytes.
    EXPECT_EQ(rm3100_configure(&mag, 400, 0x95), RM3100_READBACK_ERROR);
    EXPECT_EQ(mag.failed_register, reg);
  }
}

TEST(FirmwareRm3100, AMissingChipIsNotFound) {
  FakeBoard b;
  b.board.mag.absent = 1;
  rm3100_t mag;
  EXPECT_EQ(rm3100_init(&mag, &b.hal), RM3100_NOT_FOUND);
}

TEST(FirmwareRm3100, ResultsAreSignExtended24BitCountsAtTheCycleCountsGain) {
  FakeBoard b;
  b.motion.field_uT = {-12.5f, 40.0f, -0.2f};
  rm3100_t mag;
  ASSERT_EQ(rm3100_init(&mag, &b.hal), RM3100_OK);
  ASSERT_EQ(rm3100_configure(&mag, 200, 0x95), RM3100_OK);  // 75 Hz
  EXPECT_FALSE(b.hal.mag_drdy(b.hal.ctx));
  b.advance(14000);
  ASSERT_TRUE(b.hal.mag_drdy(b.hal.ctx));
  std::int32_t counts[3];
  rm3100_read_counts(&mag, counts);
  EXPECT_EQ(counts[0], -938);  // -12.5 uT x 75 LSB/uT, rounded
  EXPECT_EQ(counts[1], 3000);
  EXPECT_EQ(counts[2], -15);
  EXPECT_FALSE(b.hal.mag_drdy(b.hal.ctx));  // reading the results clears DRDY
}

TEST(FirmwareRm3100, TheNearestTimerRateIsChosen) {
  EXPECT_EQ(rm3100_tmrc_for_rate(600.0f), 0x92);
  EXPECT_EQ(rm3100_tmrc_for_rate(100.0f), 0x95);  // 75 Hz: ratio 1.33 beats 150 Hz's 1.5
  EXPECT_EQ(rm3100_tmrc_for_rate(140.0f), 0x94);
  EXPECT_EQ(rm3100_tmrc_for_rate(0.01f), 0x9F);
  // The cycle count caps the rate: 400 counts allow ~73 Hz whatever TMRC says.
  EXPECT_FLOAT_EQ(rm3100_effective_rate_hz(0x92, 400), 73.0f);
}

}  // namespace
}  // namespace sins::firmware::test
