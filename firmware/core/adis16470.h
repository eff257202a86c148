/* ADIS16470 driver: register access with the datasheet's stall times, configuration with
 * read-back, and the burst read (16- or 32-bit) with its checksum. */
#ifndef ADIS16470_H
#define ADIS16470_H

#include "adis16470_regs.h"
#include "sins_fw_hal.h"
#include "sins_wire.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  ADIS16470_OK = 0,
  ADIS16470_NOT_FOUND,      /* PROD_ID is not 0x4056 (not wired, not powered, wrong chip) */
  ADIS16470_READBACK_ERROR, /* a configuration register read back another value */
  ADIS16470_CHECKSUM_ERROR  /* burst checksum wrong: the sample must not be used */
} adis16470_status_t;

typedef struct {
  const sins_fw_hal_t* hal;
  uint16_t prod_id;
  uint16_t dec_rate;
  int burst32;             /* 1: 32-bit burst */
  uint8_t failed_register; /* address of the register of the last READBACK_ERROR */
  uint32_t checksum_errors;
} adis16470_t;

uint16_t adis16470_read_register(adis16470_t* imu, uint8_t address);
void adis16470_write_register(adis16470_t* imu, uint8_t address, uint16_t value);

/* Software reset (waits the reset time), then checks PROD_ID. */
adis16470_status_t adis16470_init(adis16470_t* imu, const sins_fw_hal_t* hal);

/* Writes DEC_RATE, FILT_CTRL and MSC_CTRL (DR active high, burst width) and reads each back. */
adis16470_status_t adis16470_configure(adis16470_t* imu, uint16_t dec_rate, int burst32,
                                       uint16_t filt_ctrl);

/* Burst read into `out` (t_us untouched). On CHECKSUM_ERROR `out` is undefined. */
adis16470_status_t adis16470_read_burst(adis16470_t* imu, sins_wire_imu_t* out);

/* Sum of the bytes of the burst's data words (all but the last word, the checksum). */
uint16_t adis16470_burst_checksum(const uint8_t* words_be, unsigned data_words);

#ifdef __cplusplus
}
#endif

#endif /* ADIS16470_H */
