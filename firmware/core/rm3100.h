/* RM3100 driver: presence check (REVID), continuous measurement mode with cycle counts and rate
 * read back, and the 24-bit results. */
#ifndef RM3100_H
#define RM3100_H

#include "rm3100_regs.h"
#include "sins_fw_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  RM3100_OK = 0,
  RM3100_NOT_FOUND,     /* REVID is not 0x22 */
  RM3100_READBACK_ERROR /* a configuration register read back another value */
} rm3100_status_t;

typedef struct {
  const sins_fw_hal_t* hal;
  uint8_t revid;
  uint16_t cycle_count;
  uint8_t tmrc;
  uint8_t failed_register; /* address of the register of the last READBACK_ERROR */
} rm3100_t;

void rm3100_read_registers(rm3100_t* mag, uint8_t address, uint8_t* data, size_t n);
void rm3100_write_registers(rm3100_t* mag, uint8_t address, const uint8_t* data, size_t n);

rm3100_status_t rm3100_init(rm3100_t* mag, const sins_fw_hal_t* hal);

/* Sets CCX = CCY = CCZ and TMRC, starts continuous XYZ mode; reads every register back. */
rm3100_status_t rm3100_configure(rm3100_t* mag, uint16_t cycle_count, uint8_t tmrc);

/* TMRC whose rate is nearest (by ratio) to rate_hz. */
uint8_t rm3100_tmrc_for_rate(float rate_hz);

/* Reads MX, MY, MZ (clears DRDY): sign-extended counts. */
void rm3100_read_counts(rm3100_t* mag, int32_t counts[3]);

#ifdef __cplusplus
}
#endif

#endif /* RM3100_H */
