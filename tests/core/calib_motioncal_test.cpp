// MotionCal's 68-byte calibration packet against a vector computed by hand from the layout in
// Adafruit_Sensor_Calibration's receiver (offsets[0..15] after the 117, 84 signature).
#include <gtest/gtest.h>

#include <string>

#include "core/calib/motioncal_packet.hpp"

namespace sins::calib {
namespace {

MagCalibration knownCalibration() {
  MagCalibration c;
  c.hard_iron_uT = Eigen::Vector3d(10.5, -20.25, 3.0);
  c.field_uT = 50.0;
  c.soft_iron_W << 1.0, 0.125, -0.0625,  //
      0.125, 1.25, 0.25,                 //
      -0.0625, 0.25, 0.75;
  return c;
}

TEST(CalibMotionCal, Crc16IsModbusCrc) {
  const std::string check = "123456789";  // the CRC catalogue's check string
  EXPECT_EQ(
      motionCalCrc16(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
      0x4B37);
}

TEST(CalibMotionCal, PacketMatchesHandComputedBytes) {
  // 16 floats: 6 zeros (accel, gyro), b = 10.5 (0x41280000), -20.25 (0xC1A20000), 3 (0x40400000),
  // field 50 (0x42480000), W00 1 (0x3F800000), W11 1.25 (0x3FA00000), W22 0.75 (0x3F400000),
  // W01 0.125 (0x3E000000), W02 -0.0625 (0xBD800000), W12 0.25 (0x3E800000); CRC 0xCAE2.
  const MotionCalPacket expected = {
      0x75, 0x54, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x28, 0x41, 0x00, 0x00, 0xA2, 0xC1, 0x00, 0x00, 0x40, 0x40, 0x00, 0x00, 0x48, 0x42,
      0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0xA0, 0x3F, 0x00, 0x00, 0x40, 0x3F, 0x00, 0x00,
      0x00, 0x3E, 0x00, 0x00, 0x80, 0xBD, 0x00, 0x00, 0x80, 0x3E, 0xE2, 0xCA};
  const MotionCalPacket p = motionCalPacket(knownCalibration());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i], expected[i]) << "byte " << i;
  }
  EXPECT_EQ(motionCalCrc16(p), 0);  // what the receiver checks
}

TEST(CalibMotionCal, PacketReadsBackAndRejectsDamage) {
  const MotionCalPacket p = motionCalPacket(knownCalibration());
  const auto back = parseMotionCalPacket(p);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->hard_iron_uT, knownCalibration().hard_iron_uT);
  EXPECT_EQ(back->soft_iron_W, knownCalibration().soft_iron_W);
  EXPECT_EQ(back->field_uT, 50.0);
  MotionCalPacket damaged = p;
  damaged[40] ^= 0x01;
  EXPECT_FALSE(parseMotionCalPacket(damaged).has_value());
  EXPECT_FALSE(parseMotionCalPacket(std::span(p).first(52)).has_value());
}

}  // namespace
}  // namespace sins::calib
