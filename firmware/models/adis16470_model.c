#include "adis16470_model.h"

#include <string.h>

#include "adis16470_regs.h"
#include "sins_wire.h"

#define REG(m, a) ((m)->regs[(a) >> 1])

static void power_on_defaults(adis16470_model_t* m) {
  memset(m->regs, 0, sizeof m->regs);
  REG(m, ADIS16470_REG_MSC_CTRL) = ADIS16470_MSC_CTRL_DEFAULT;
  REG(m, ADIS16470_REG_UP_SCALE) = 0x07D0;
  REG(m, ADIS16470_REG_NULL_CNFG) = 0x070A;
  REG(m, ADIS16470_REG_FIRM_REV) = 0x0104;
  REG(m, ADIS16470_REG_PROD_ID) = SINS_WIRE_ADIS16470_PROD_ID;
  REG(m, ADIS16470_REG_SERIAL_NUM) = 0x1234;
  memset(m->sum_gyro, 0, sizeof m->sum_gyro);
  memset(m->sum_accel, 0, sizeof m->sum_accel);
  m->sum_temp = 0;
  m->summed = 0;
}

void adis16470_model_init(adis16470_model_t* m) {
  memset(m, 0, sizeof *m);
  m->ignore_writes_to = -1;
  power_on_defaults(m);
}

uint16_t adis16470_model_register(const adis16470_model_t* m, uint8_t address) {
  return m->regs[(address & 0x7Eu) >> 1];
}

static int64_t mean(int64_t sum, uint32_t n) {
  return (sum >= 0 ? sum + n / 2 : sum - (int64_t)(n / 2)) / (int64_t)n;
}

int adis16470_model_sample(adis16470_model_t* m, const int32_t gyro32[3], const int32_t accel32[3],
                           int16_t temp_out) {
  int i;
  for (i = 0; i < 3; ++i) {
    m->sum_gyro[i] += gyro32[i];
    m->sum_accel[i] += accel32[i];
  }
  m->sum_temp += temp_out;
  if (++m->summed < (uint32_t)REG(m, ADIS16470_REG_DEC_RATE) + 1u)
    return 0;
  for (i = 0; i < 3; ++i) {
    const uint32_t g = (uint32_t)(int32_t)mean(m->sum_gyro[i], m->summed);
    const uint32_t a = (uint32_t)(int32_t)mean(m->sum_accel[i], m->summed);
    REG(m, ADIS16470_REG_X_GYRO_LOW + 4u * (unsigned)i) = (uint16_t)(g & 0xFFFFu);
    REG(m, ADIS16470_REG_X_GYRO_OUT + 4u * (unsigned)i) = (uint16_t)(g >> 16);
    REG(m, ADIS16470_REG_X_ACCL_LOW + 4u * (unsigned)i) = (uint16_t)(a & 0xFFFFu);
    REG(m, ADIS16470_REG_X_ACCL_OUT + 4u * (unsigned)i) = (uint16_t)(a >> 16);
    m->sum_gyro[i] = m->sum_accel[i] = 0;
  }
  REG(m, ADIS16470_REG_TEMP_OUT) = (uint16_t)(int16_t)(m->sum_temp / (int32_t)m->summed);
  REG(m, ADIS16470_REG_DATA_CNTR) = (uint16_t)(REG(m, ADIS16470_REG_DATA_CNTR) + 1u);
  REG(m, ADIS16470_REG_DIAG_STAT) |= m->diag_inject;
  m->sum_temp = 0;
  m->summed = 0;
  return 1;
}

static int writable(uint8_t address) {
  return (address >= ADIS16470_REG_XG_BIAS_LOW && address <= ADIS16470_REG_FILT_CTRL + 1u) ||
         (address >= ADIS16470_REG_MSC_CTRL && address <= ADIS16470_REG_GLOB_CMD + 1u) ||
         (address >= ADIS16470_REG_USER_SCR1 && address <= ADIS16470_REG_USER_SCR3 + 1u);
}

static void write_byte(adis16470_model_t* m, uint8_t address, uint8_t value) {
  uint16_t* reg = &m->regs[address >> 1];
  if (!writable(address) || (int)(address & 0x7Eu) == m->ignore_writes_to)
    return;
  if (address & 1u)
    *reg = (uint16_t)((*reg & 0x00FFu) | (value << 8));
  else
    *reg = (uint16_t)((*reg & 0xFF00u) | value);
  if ((address & 0x7Eu) == ADIS16470_REG_GLOB_CMD) {
    if (*reg & ADIS16470_GLOB_CMD_SOFTWARE_RESET) {
      power_on_defaults(m);
      ++m->resets;
    }
    *reg = 0; /* command bits clear themselves */
  }
}

static uint16_t read_word(adis16470_model_t* m, uint8_t address) {
  const uint16_t v = adis16470_model_register(m, address);
  if ((address & 0x7Eu) == ADIS16470_REG_DIAG_STAT)
    REG(m, ADIS16470_REG_DIAG_STAT) = 0; /* clear on read */
  return v;
}

/* Burst words after the command: DIAG_STAT, gyro, accel (LOW then OUT in 32-bit mode), TEMP_OUT,
 * DATA_CNTR, then the sum of the bytes of all of them. */
static unsigned burst_words(adis16470_model_t* m, uint16_t* words) {
  const int wide = (REG(m, ADIS16470_REG_MSC_CTRL) & ADIS16470_MSC_BURST32) != 0;
  unsigned n = 0, i;
  uint16_t sum = 0;
  words[n++] = read_word(m, ADIS16470_REG_DIAG_STAT);
  for (i = 0; i < 6; ++i) {
    const uint8_t out =
        (uint8_t)((i < 3 ? ADIS16470_REG_X_GYRO_OUT : ADIS16470_REG_X_ACCL_OUT) + 4u * (i % 3u));
    if (wide)
      words[n++] = REG(m, out - 2u);
    words[n++] = REG(m, out);
  }
  words[n++] = REG(m, ADIS16470_REG_TEMP_OUT);
  words[n++] = REG(m, ADIS16470_REG_DATA_CNTR);
  for (i = 0; i < n; ++i)
    sum = (uint16_t)(sum + (words[i] >> 8) + (words[i] & 0xFFu));
  if (m->corrupt_bursts > 0) {
    --m->corrupt_bursts;
    sum = (uint16_t)(sum ^ 0x0100u);
  }
  words[n++] = sum;
  return n;
}

void adis16470_model_spi(adis16470_model_t* m, const uint8_t* tx, uint8_t* rx, size_t n) {
  uint16_t burst[ADIS16470_BURST32_WORDS];
  unsigned burst_len = 0, burst_pos = 0;
  size_t i;
  if (m->absent) {
    if (rx)
      memset(rx, 0xFF, n);
    return;
  }
  for (i = 0; i + 1u < n; i += 2u) {
    const uint16_t in = (uint16_t)((tx[i] << 8) | tx[i + 1u]);
    uint16_t out;
    if (burst_len > 0) { /* inside a burst: MOSI is ignored */
      out = burst_pos < burst_len ? burst[burst_pos++] : 0;
    } else {
      out = m->pending;
      if (i == 0 && in == ADIS16470_BURST_CMD) {
        burst_len = burst_words(m, burst);
        ++m->bursts;
        m->pending = 0;
      } else if (in & 0x8000u) {
        write_byte(m, (uint8_t)((in >> 8) & 0x7Fu), (uint8_t)(in & 0xFFu));
        m->pending = 0;
      } else {
        m->pending = read_word(m, (uint8_t)((in >> 8) & 0x7Fu));
      }
    }
    if (rx) {
      rx[i] = (uint8_t)(out >> 8);
      rx[i + 1u] = (uint8_t)(out & 0xFFu);
    }
  }
}
