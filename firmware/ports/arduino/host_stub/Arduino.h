// Minimal Arduino API for compiling and running the sketch on the host (no Arduino IDE in CI):
// only what sins_firmware.ino uses. The pins and the SPI bus lead to the register-level sensor
// models (arduino_stub.cpp); tests drive time with arduino_stub.hpp.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#define HIGH 1
#define LOW 0
#define INPUT 0
#define OUTPUT 1
#define RISING 3

void pinMode(int pin, int mode);
void digitalWrite(int pin, int value);
int digitalRead(int pin);
int digitalPinToInterrupt(int pin);
void attachInterrupt(int interrupt, void (*handler)(), int mode);
uint32_t micros();
void delayMicroseconds(uint32_t us);

class HardwareSerial {
 public:
  void begin(unsigned long baud);
  int availableForWrite();
  size_t write(const uint8_t* data, size_t n);
  int available();
  int read();
};
extern HardwareSerial Serial;
