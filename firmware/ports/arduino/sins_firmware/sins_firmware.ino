// SINS reference firmware, Arduino port (Teensy 4.x, RP2040, ESP32 class boards): the portable
// core (firmware/core) on the Arduino SPI, Serial and EEPROM APIs. Copy firmware/core/*.c/*.h and
// io/wire/sins_*.h next to this file; wiring, pins and SPI modes: docs/firmware.md.
#include <Arduino.h>
#include <EEPROM.h>
#include <SPI.h>

#include "sins_fw.h"

// Pins (change them for your board).
const int kImuCsPin = 10;
const int kImuDrPin = 2;  // ADIS16470 DR, active high: the rising edge starts a burst
const int kMagCsPin = 9;
const int kMagDrdyPin = 3;  // RM3100 DRDY, high while a measurement is ready
const unsigned long kBaud = 921600;
const int kEepromBase = 0;  // SINS_FW_CAL_RECORD_SIZE bytes from here

// ADIS16470: mode 3, 1 MHz (the burst's limit; registers allow 2 MHz). RM3100: mode 0, 1 MHz.
const SPISettings kImuSpi(1000000, MSBFIRST, SPI_MODE3);
const SPISettings kMagSpi(1000000, MSBFIRST, SPI_MODE0);

static sins_fw_t fw;

static void spiTransfer(void*, sins_fw_spi_device_t device, const uint8_t* tx, uint8_t* rx,
                        size_t n) {
  uint8_t buf[2 + 2 * ADIS16470_BURST32_WORDS];  // the largest transaction: a 32-bit burst
  const int cs = device == SINS_FW_SPI_IMU ? kImuCsPin : kMagCsPin;
  if (n > sizeof buf)
    return;
  memcpy(buf, tx, n);
  SPI.beginTransaction(device == SINS_FW_SPI_IMU ? kImuSpi : kMagSpi);
  digitalWrite(cs, LOW);
  SPI.transfer(buf, n);  // in place: buf now holds what came in
  digitalWrite(cs, HIGH);
  SPI.endTransaction();
  if (rx)
    memcpy(rx, buf, n);
}

static int magDrdy(void*) {
  return digitalRead(kMagDrdyPin) == HIGH;
}

static uint32_t microsNow(void*) {
  return micros();
}

static void delayUs(void*, uint32_t us) {
  delayMicroseconds(us);
}

static size_t uartWrite(void*, const uint8_t* data, size_t n) {
  const int room = Serial.availableForWrite();  // never block the loop on the UART
  if (room <= 0)
    return 0;
  return Serial.write(data, static_cast<size_t>(room) < n ? static_cast<size_t>(room) : n);
}

static size_t uartRead(void*, uint8_t* data, size_t cap) {
  size_t n = 0;
  while (n < cap && Serial.available() > 0)
    data[n++] = static_cast<uint8_t>(Serial.read());
  return n;
}

static int store(void*, const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i)
    EEPROM.write(kEepromBase + static_cast<int>(i), data[i]);
#if defined(ARDUINO_ARCH_RP2040) || defined(ESP32)
  return EEPROM.commit() ? 0 : -1;  // flash-emulated EEPROM
#else
  return 0;
#endif
}

static int load(void*, uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i)
    data[i] = EEPROM.read(kEepromBase + static_cast<int>(i));
  return 0;  // the record's magic and CRC tell a blank EEPROM from a calibration
}

static void onImuDataReady() {
  sins_fw_imu_data_ready(&fw, micros());
}

static const sins_fw_hal_t kHal = {nullptr,   spiTransfer, magDrdy, microsNow, delayUs,
                                   uartWrite, uartRead,    store,   load};

void setup() {
  Serial.begin(kBaud);
#if defined(ARDUINO_ARCH_RP2040) || defined(ESP32)
  EEPROM.begin(256);
#endif
  pinMode(kImuCsPin, OUTPUT);
  digitalWrite(kImuCsPin, HIGH);
  pinMode(kMagCsPin, OUTPUT);
  digitalWrite(kMagCsPin, HIGH);
  pinMode(kImuDrPin, INPUT);
  pinMode(kMagDrdyPin, INPUT);
  SPI.begin();
  sins_fw_config_t config;
  sins_fw_default_config(&config);
  sins_fw_init(&fw, &kHal, &config);
  attachInterrupt(digitalPinToInterrupt(kImuDrPin), onImuDataReady, RISING);
}

void loop() {
  sins_fw_poll(&fw);
}
