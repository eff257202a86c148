// The Arduino sketch, compiled on the host against the Arduino API stub, runs the firmware on
// the sensor models: the same HAL calls as the fake-board tests, through SPI.transfer(),
// digitalRead(), attachInterrupt(), Serial and EEPROM.
#include <gtest/gtest.h>

#include "arduino_stub.hpp"
#include "io/wire/binary_decoder.hpp"
#include "sins_fw.h"

namespace {

std::vector<sins::wire::Event> runSketch(std::uint32_t us) {
  for (std::uint32_t t = 0; t < us; t += 50) {
    arduino_stub::advance(50);
    loop();
  }
  std::vector<sins::wire::Event> events;
  sins::wire::BinaryDecoder decoder;
  auto& out = arduino_stub::serialOut();
  decoder.feed(out.data(), out.size(), events);
  out.clear();
  return events;
}

template <typename T>
std::size_t count(const std::vector<sins::wire::Event>& events) {
  std::size_t n = 0;
  for (const auto& e : events)
    n += std::holds_alternative<T>(e) ? 1u : 0u;
  return n;
}

TEST(FirmwareArduinoSketch, StreamsBothSensorsThroughTheArduinoApi) {
  arduino_stub::reset();
  setup();
  const auto events = runSketch(500000);
  EXPECT_EQ(count<sins::wire::DeviceInfoEvent>(events), 1u);
  EXPECT_GE(count<sins::wire::ImuEvent>(events), 990u);  // 2000 Hz
  EXPECT_GE(count<sins::wire::MagEvent>(events), 36u);   // 75 Hz
  // SPI modes and clocks as docs/firmware.md gives them.
  ASSERT_NE(arduino_stub::lastSettings(10), nullptr);
  EXPECT_EQ(arduino_stub::lastSettings(10)->mode, SPI_MODE3);
  EXPECT_EQ(arduino_stub::lastSettings(10)->clock_hz, 1000000u);
  ASSERT_NE(arduino_stub::lastSettings(9), nullptr);
  EXPECT_EQ(arduino_stub::lastSettings(9)->mode, SPI_MODE0);
}

TEST(FirmwareArduinoSketch, StoresTheCalibrationInEepromAndReadsItBack) {
  arduino_stub::reset();
  setup();
  runSketch(10000);
  sins_wire_calibration_t cal{};
  cal.hard_iron_uT[0] = 1.5f;
  cal.soft_iron[0] = cal.soft_iron[4] = cal.soft_iron[8] = 0.98765f;
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  std::size_t n = sins_wire_encode_upload_calibration(frame, sizeof frame, 1, &cal);
  n += sins_wire_encode_read_calibration(frame + n, sizeof frame - n, 2);
  arduino_stub::serialIn().insert(arduino_stub::serialIn().end(), frame, frame + n);
  const auto events = runSketch(20000);
  bool read_back = false;
  for (const auto& e : events)
    if (const auto* c = std::get_if<sins::wire::CalibrationEvent>(&e))
      read_back =
          c->status == SINS_WIRE_CAL_VALID && std::memcmp(&c->calibration, &cal, sizeof cal) == 0;
  EXPECT_TRUE(read_back);
  // After a reset of the board (EEPROM kept) the firmware finds it again.
  setup();
  const auto info = runSketch(1000);
  ASSERT_EQ(count<sins::wire::DeviceInfoEvent>(info), 1u);
  for (const auto& e : info) {
    if (const auto* d = std::get_if<sins::wire::DeviceInfoEvent>(&e)) {
      EXPECT_TRUE(d->info.flags & SINS_WIRE_INFO_FLAG_CALIBRATED);
    }
  }
}

}  // namespace
