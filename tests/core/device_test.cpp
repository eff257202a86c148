#include <gtest/gtest.h>

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"

namespace sins {
namespace {

TEST(Adis16470, SixteenBitScaleFactorsFromDatasheet) {
  adis16470::Burst b;
  b.gyro = {10, -900, 0};     // 1 °/s, -90 °/s
  b.accel = {800, 0, -8000};  // 1 g, -10 g
  b.temp_out = 100;           // 25 + 10 °C
  const ImuSample s = adis16470::toSi(b, 1.5);
  EXPECT_NEAR(s.gyro_body_rad_s.x(), 1.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(s.gyro_body_rad_s.y(), -90.0 * kDegToRad, 1e-13);
  EXPECT_NEAR(s.acc_body_m_s2.x(), kStandardGravity_m_s2, 1e-12);
  EXPECT_NEAR(s.acc_body_m_s2.z(), -10.0 * kStandardGravity_m_s2, 1e-11);
  EXPECT_NEAR(s.temperature_c, 35.0, 1e-12);
  EXPECT_EQ(s.t_s, 1.5);
}

TEST(Adis16470, ThirtyTwoBitScaleFactorsFromDatasheet) {
  adis16470::Burst b;
  b.wide32 = true;
  b.gyro = {655360, 0, 0};
  b.accel = {0, 52428800, 0};
  const ImuSample s = adis16470::toSi(b, 0.0);
  EXPECT_NEAR(s.gyro_body_rad_s.x(), kDegToRad, 1e-15);
  EXPECT_NEAR(s.acc_body_m_s2.y(), kStandardGravity_m_s2, 1e-12);
}

TEST(Rm3100, GainFromCycleCountAndSignExtension) {
  EXPECT_EQ(rm3100::gainLsbPerMicroTesla(200).value(), 75.0);
  EXPECT_EQ(rm3100::gainLsbPerMicroTesla(50).value(), 20.0);
  EXPECT_FALSE(rm3100::gainLsbPerMicroTesla(123).has_value());
  EXPECT_EQ(rm3100::signExtend24(0x7FFFFFu), rm3100::kCountMax);
  EXPECT_EQ(rm3100::signExtend24(0x800000u), rm3100::kCountMin);
  EXPECT_EQ(rm3100::signExtend24(0xFFFFFFu), -1);
}

}  // namespace
}  // namespace sins
