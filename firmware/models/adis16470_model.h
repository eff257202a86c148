/* Register-level model of the ADIS16470 as seen from its SPI pins: the 16-bit word protocol
 * with its one-word read latency, byte writes, the 16/32-bit burst with its checksum, DEC_RATE
 * decimation of the 2000 SPS internal samples, DATA_CNTR and DIAG_STAT, software reset. Faults
 * can be injected. Used by the host tests (fake HAL) and by the QEMU port, which has no real
 * sensor on its SPI bus. */
#ifndef ADIS16470_MODEL_H
#define ADIS16470_MODEL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint16_t regs[64]; /* by byte address / 2 */
  /* Decimation: sums of the internal samples since the last output sample. */
  int64_t sum_gyro[3], sum_accel[3];
  int32_t sum_temp;
  uint32_t summed;
  /* SPI state */
  uint16_t pending; /* shifted out with the next word */
  /* Faults */
  int absent;              /* nothing on the bus: MISO reads 0xFF */
  uint32_t corrupt_bursts; /* the next N bursts carry a wrong checksum */
  int ignore_writes_to;    /* byte address (even) whose writes are ignored, -1 for none */
  uint16_t diag_inject;    /* DIAG_STAT bits raised at every output sample */
  /* Counters for tests */
  uint32_t bursts, resets;
} adis16470_model_t;

void adis16470_model_init(adis16470_model_t* m);

/* One internal 2000 SPS sample in 32-bit units (655 360 LSB per deg/s, 52 428 800 LSB per g).
 * Returns 1 when it completes an output sample (DR rising edge). */
int adis16470_model_sample(adis16470_model_t* m, const int32_t gyro32[3], const int32_t accel32[3],
                           int16_t temp_out);

/* One chip-select-low transaction of n bytes (rx may be NULL). */
void adis16470_model_spi(adis16470_model_t* m, const uint8_t* tx, uint8_t* rx, size_t n);

uint16_t adis16470_model_register(const adis16470_model_t* m, uint8_t address);

#ifdef __cplusplus
}
#endif

#endif /* ADIS16470_MODEL_H */
