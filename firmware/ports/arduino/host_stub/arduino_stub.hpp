#pragma once
// Test control of the host Arduino stub: the sensor models behind the pins, the clock, what the
// sketch wrote to Serial and what the host sends it.
#include <cstdint>
#include <deque>
#include <vector>

#include "SPI.h"
#include "sensor_board.h"

void setup();
void loop();

namespace arduino_stub {

/// Resets the stub: sensors at power-on (constant motion: 1 g on z, a fixed field), clock at 0.
void reset();
/// Moves the clock on; DR rising edges call the sketch's attached interrupt.
void advance(std::uint32_t us);
sensor_board_t& board();
std::vector<std::uint8_t>& serialOut();
std::deque<std::uint8_t>& serialIn();
/// The SPI settings of the last transaction per chip select pin, and how many there were.
const SPISettings* lastSettings(int cs_pin);
unsigned transactions(int cs_pin);

}  // namespace arduino_stub
