// The host Arduino stub: Serial into byte buffers, SPI.transfer() to the sensor model whose chip
// select is low, digitalRead() of the RM3100 DRDY pin, attachInterrupt() on the ADIS16470 DR pin,
// EEPROM in RAM, micros() a clock the test moves.
#include <map>

#include "EEPROM.h"
#include "arduino_stub.hpp"

HardwareSerial Serial;
SPIClass SPI;
EEPROMClass EEPROM;

namespace {

// The board as sins_firmware.ino wires it.
constexpr int kImuCsPin = 10, kMagCsPin = 9, kImuDrPin = 2, kMagDrdyPin = 3;

struct Stub {
  sensor_board_t board{};
  std::uint32_t now_us = 0;
  std::map<int, int> pin_level;
  void (*dr_handler)() = nullptr;
  std::vector<std::uint8_t> serial_out;
  std::deque<std::uint8_t> serial_in;
  std::uint8_t eeprom[4096] = {};
  SPISettings current{0, 0, 0};
  std::map<int, SPISettings> last_settings;
  std::map<int, unsigned> transactions;
};
Stub g;

void constantImu(void*, std::uint32_t, std::int32_t g32[3], std::int32_t a32[3], std::int16_t* t) {
  for (int i = 0; i < 3; ++i)
    g32[i] = a32[i] = 0;
  a32[2] = 52428800;  // 1 g
  *t = 0;
}

void constantField(void*, std::uint32_t, float f[3]) {
  f[0] = 20.0f;
  f[1] = 0.0f;
  f[2] = -40.0f;
}

}  // namespace

namespace arduino_stub {

void reset() {
  g = Stub{};
  std::memset(g.eeprom, 0xFF, sizeof g.eeprom);  // erased
  const sensor_feed_t feed{nullptr, constantImu, constantField};
  sensor_board_init(&g.board, &feed, 0);
}

void advance(std::uint32_t us) {
  g.now_us += us;
  std::uint32_t edge_us = 0;
  if (sensor_board_advance(&g.board, g.now_us, &edge_us) > 0 && g.dr_handler)
    g.dr_handler();
}

sensor_board_t& board() {
  return g.board;
}
std::vector<std::uint8_t>& serialOut() {
  return g.serial_out;
}
std::deque<std::uint8_t>& serialIn() {
  return g.serial_in;
}
const SPISettings* lastSettings(int cs_pin) {
  const auto it = g.last_settings.find(cs_pin);
  return it == g.last_settings.end() ? nullptr : &it->second;
}
unsigned transactions(int cs_pin) {
  return g.transactions[cs_pin];
}

}  // namespace arduino_stub

void pinMode(int, int) {}
void digitalWrite(int pin, int value) {
  g.pin_level[pin] = value;
}
int digitalRead(int pin) {
  if (pin == kMagDrdyPin)
    return sensor_board_mag_drdy(&g.board) ? HIGH : LOW;
  return g.pin_level[pin];
}
int digitalPinToInterrupt(int pin) {
  return pin;
}
void attachInterrupt(int interrupt, void (*handler)(), int) {
  if (interrupt == kImuDrPin)
    g.dr_handler = handler;
}
uint32_t micros() {
  return g.now_us;
}
void delayMicroseconds(uint32_t us) {
  arduino_stub::advance(us);
}

void HardwareSerial::begin(unsigned long) {}
int HardwareSerial::availableForWrite() {
  return 64;  // a typical USB CDC / UART FIFO
}
size_t HardwareSerial::write(const uint8_t* data, size_t n) {
  g.serial_out.insert(g.serial_out.end(), data, data + n);
  return n;
}
int HardwareSerial::available() {
  return static_cast<int>(g.serial_in.size());
}
int HardwareSerial::read() {
  if (g.serial_in.empty())
    return -1;
  const int b = g.serial_in.front();
  g.serial_in.pop_front();
  return b;
}

void SPIClass::begin() {}
void SPIClass::beginTransaction(const SPISettings& settings) {
  g.current = settings;
}
void SPIClass::transfer(void* buf, size_t n) {
  auto* bytes = static_cast<std::uint8_t*>(buf);
  std::uint8_t tx[64];
  const bool imu = g.pin_level[kImuCsPin] == LOW, mag = g.pin_level[kMagCsPin] == LOW;
  if (n > sizeof tx || imu == mag)
    return;  // no chip (or two) selected: nothing answers
  const int cs = imu ? kImuCsPin : kMagCsPin;
  std::memcpy(tx, bytes, n);
  sensor_board_spi(&g.board, imu ? SINS_FW_SPI_IMU : SINS_FW_SPI_MAG, tx, bytes, n);
  g.last_settings.insert_or_assign(cs, g.current);
  ++g.transactions[cs];
}
void SPIClass::endTransaction() {}

uint8_t EEPROMClass::read(int address) {
  return g.eeprom[address];
}
void EEPROMClass::write(int address, uint8_t value) {
  g.eeprom[address] = value;
}
