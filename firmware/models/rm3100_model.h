/* Register-level model of the RM3100 on SPI: address byte with read bit and auto-increment,
 * cycle-count, TMRC and CMM registers, continuous measurements at the rate TMRC and the cycle
 * count allow, DRDY (pin and STATUS bit, cleared by reading the results), 24-bit big-endian
 * two's-complement results at the cycle count's gain. Faults can be injected. */
#ifndef RM3100_MODEL_H
#define RM3100_MODEL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint8_t regs[0x40];
  float field_uT[3]; /* the field the sensor sits in, sensor axes */
  uint32_t now_us;
  uint32_t next_measurement_us;
  int drdy;
  /* Faults */
  int absent;           /* nothing on the bus: MISO reads 0xFF */
  int ignore_writes_to; /* register address whose writes are ignored, -1 for none */
  uint32_t measurements;
} rm3100_model_t;

void rm3100_model_init(rm3100_model_t* m);
void rm3100_model_set_field(rm3100_model_t* m, const float field_uT[3]);
/* Advances the model's clock; completes the measurements due by now_us. */
void rm3100_model_advance(rm3100_model_t* m, uint32_t now_us);
void rm3100_model_spi(rm3100_model_t* m, const uint8_t* tx, uint8_t* rx, size_t n);
int rm3100_model_drdy(const rm3100_model_t* m);
uint16_t rm3100_model_cycle_count(const rm3100_model_t* m, int axis);

#ifdef __cplusplus
}
#endif

#endif /* RM3100_MODEL_H */
