#pragma once
#include "Arduino.h"

#define MSBFIRST 1
#define SPI_MODE0 0
#define SPI_MODE3 3

struct SPISettings {
  SPISettings(uint32_t clock_hz, int bit_order, int mode)
      : clock_hz(clock_hz), bit_order(bit_order), mode(mode) {}
  uint32_t clock_hz;
  int bit_order;
  int mode;
};

class SPIClass {
 public:
  void begin();
  void beginTransaction(const SPISettings& settings);
  void transfer(void* buf, size_t n);  // full duplex, in place
  void endTransaction();
};
extern SPIClass SPI;
