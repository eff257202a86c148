#include "rm3100.h"

#include "sins_wire.h"

/* Largest transaction: address byte + 9 result bytes. */
#define RM3100_MAX_BYTES 10u

void rm3100_read_registers(rm3100_t* mag, uint8_t address, uint8_t* data, size_t n) {
  uint8_t tx[RM3100_MAX_BYTES] = {0};
  uint8_t rx[RM3100_MAX_BYTES];
  size_t i;
  if (n + 1u > RM3100_MAX_BYTES)
    n = RM3100_MAX_BYTES - 1u;
  tx[0] = (uint8_t)(RM3100_READ_BIT | address);
  mag->hal->spi_transfer(mag->hal->ctx, SINS_FW_SPI_MAG, tx, rx, n + 1u);
  for (i = 0; i < n; ++i)
    data[i] = rx[i + 1u];
}

void rm3100_write_registers(rm3100_t* mag, uint8_t address, const uint8_t* data, size_t n) {
  uint8_t tx[RM3100_MAX_BYTES];
  size_t i;
  if (n + 1u > RM3100_MAX_BYTES)
    n = RM3100_MAX_BYTES - 1u;
  tx[0] = (uint8_t)(address & 0x7Fu);
  for (i = 0; i < n; ++i)
    tx[i + 1u] = data[i];
  mag->hal->spi_transfer(mag->hal->ctx, SINS_FW_SPI_MAG, tx, NULL, n + 1u);
}

rm3100_status_t rm3100_init(rm3100_t* mag, const sins_fw_hal_t* hal) {
  mag->hal = hal;
  mag->cycle_count = 0;
  mag->tmrc = 0;
  mag->failed_register = 0;
  rm3100_read_registers(mag, RM3100_REG_REVID, &mag->revid, 1);
  return mag->revid == SINS_WIRE_RM3100_REVID ? RM3100_OK : RM3100_NOT_FOUND;
}

static int verify(rm3100_t* mag, uint8_t address, const uint8_t* want, size_t n) {
  uint8_t got[RM3100_MAX_BYTES];
  size_t i;
  rm3100_read_registers(mag, address, got, n);
  for (i = 0; i < n; ++i) {
    if (got[i] != want[i]) {
      mag->failed_register = (uint8_t)(address + i);
      return 0;
    }
  }
  return 1;
}

rm3100_status_t rm3100_configure(rm3100_t* mag, uint16_t cycle_count, uint8_t tmrc) {
  uint8_t cc[6];
  const uint8_t cmm = RM3100_CMM_CONTINUOUS_XYZ;
  int i;
  for (i = 0; i < 3; ++i) {
    cc[2 * i] = (uint8_t)(cycle_count >> 8);
    cc[2 * i + 1] = (uint8_t)(cycle_count & 0xFFu);
  }
  rm3100_write_registers(mag, RM3100_REG_CCX, cc, sizeof cc);
  rm3100_write_registers(mag, RM3100_REG_TMRC, &tmrc, 1);
  rm3100_write_registers(mag, RM3100_REG_CMM, &cmm, 1); /* last: starts with the new settings */
  if (!verify(mag, RM3100_REG_CCX, cc, sizeof cc) || !verify(mag, RM3100_REG_TMRC, &tmrc, 1) ||
      !verify(mag, RM3100_REG_CMM, &cmm, 1))
    return RM3100_READBACK_ERROR;
  mag->cycle_count = cycle_count;
  mag->tmrc = tmrc;
  return RM3100_OK;
}

uint8_t rm3100_tmrc_for_rate(float rate_hz) {
  uint8_t best = RM3100_TMRC_DEFAULT;
  float best_ratio = 0.0f;
  unsigned t;
  for (t = RM3100_TMRC_FASTEST; t <= RM3100_TMRC_SLOWEST; ++t) {
    const float r = rm3100_tmrc_rate_hz(t);
    const float ratio = r > rate_hz ? r / rate_hz : rate_hz / r;
    if (best_ratio == 0.0f || ratio < best_ratio) {
      best_ratio = ratio;
      best = (uint8_t)t;
    }
  }
  return best;
}

static int32_t sign_extend24(const uint8_t* be) {
  const uint32_t u = ((uint32_t)be[0] << 16) | ((uint32_t)be[1] << 8) | be[2];
  return (u & 0x800000u) ? (int32_t)(u | 0xFF000000u) : (int32_t)u;
}

void rm3100_read_counts(rm3100_t* mag, int32_t counts[3]) {
  uint8_t raw[9];
  int i;
  rm3100_read_registers(mag, RM3100_REG_MX, raw, sizeof raw);
  for (i = 0; i < 3; ++i)
    counts[i] = sign_extend24(raw + 3 * i);
}
