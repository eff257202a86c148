// The firmware announces the scale factors of sins_wire.h; the host converts with those of
// core/device. They must be the same numbers.
#include <gtest/gtest.h>

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"
#include "sins_wire.h"

namespace {

TEST(FirmwareScaleFactors, WireConstantsAreTheHostsConversionFactors) {
  EXPECT_DOUBLE_EQ(SINS_WIRE_IMU16_GYRO_LSB_PER_DEG_S,
                   1.0 / sins::adis16470::kGyroDegPerSecPerLsb16);
  EXPECT_DOUBLE_EQ(SINS_WIRE_IMU16_ACCEL_LSB_PER_G, 1.0 / sins::adis16470::kAccelGPerLsb16);
  EXPECT_DOUBLE_EQ(SINS_WIRE_IMU32_GYRO_LSB_PER_DEG_S, sins::adis16470::kGyroLsbPerDegPerSec32);
  EXPECT_DOUBLE_EQ(SINS_WIRE_IMU32_ACCEL_LSB_PER_G, sins::adis16470::kAccelLsbPerG32);
  EXPECT_DOUBLE_EQ(SINS_WIRE_ADIS16470_GYRO_RANGE_DEG_S, sins::adis16470::kGyroRange_deg_s);
  EXPECT_DOUBLE_EQ(SINS_WIRE_ADIS16470_ACCEL_RANGE_G, sins::adis16470::kAccelRange_g);
  for (unsigned cc = 0; cc <= 500; ++cc) {
    const auto host = sins::rm3100::gainLsbPerMicroTesla(static_cast<std::uint16_t>(cc));
    EXPECT_DOUBLE_EQ(sins_wire_rm3100_gain(static_cast<std::uint16_t>(cc)), host ? *host : 0.0)
        << cc;
  }
}

}  // namespace
