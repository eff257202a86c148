#include "rm3100_model.h"

#include <string.h>

#include "rm3100_regs.h"
#include "sins_wire.h"

void rm3100_model_init(rm3100_model_t* m) {
  int i;
  memset(m, 0, sizeof *m);
  m->ignore_writes_to = -1;
  for (i = 0; i < 3; ++i) {
    m->regs[RM3100_REG_CCX + 2 * i] = (uint8_t)(RM3100_CYCLE_COUNT_DEFAULT >> 8);
    m->regs[RM3100_REG_CCX + 2 * i + 1] = (uint8_t)(RM3100_CYCLE_COUNT_DEFAULT & 0xFFu);
  }
  m->regs[RM3100_REG_TMRC] = RM3100_TMRC_DEFAULT;
  m->regs[RM3100_REG_REVID] = SINS_WIRE_RM3100_REVID;
}

uint16_t rm3100_model_cycle_count(const rm3100_model_t* m, int axis) {
  return (uint16_t)((m->regs[RM3100_REG_CCX + 2 * axis] << 8) |
                    m->regs[RM3100_REG_CCX + 2 * axis + 1]);
}

void rm3100_model_set_field(rm3100_model_t* m, const float field_uT[3]) {
  memcpy(m->field_uT, field_uT, sizeof m->field_uT);
}

static uint32_t period_us(const rm3100_model_t* m) {
  const float rate =
      rm3100_effective_rate_hz(m->regs[RM3100_REG_TMRC], rm3100_model_cycle_count(m, 0));
  return rate > 0.0f ? (uint32_t)(1e6f / rate) : 0u;
}

static void measure(rm3100_model_t* m) {
  int axis;
  for (axis = 0; axis < 3; ++axis) {
    const float gain = sins_wire_rm3100_gain(rm3100_model_cycle_count(m, axis));
    float c = m->field_uT[axis] * gain;
    int32_t counts;
    c = c >= 0.0f ? c + 0.5f : c - 0.5f;
    counts = (int32_t)c;
    if (counts > 8388607)
      counts = 8388607;
    if (counts < -8388608)
      counts = -8388608;
    m->regs[RM3100_REG_MX + 3 * axis] = (uint8_t)(((uint32_t)counts >> 16) & 0xFFu);
    m->regs[RM3100_REG_MX + 3 * axis + 1] = (uint8_t)(((uint32_t)counts >> 8) & 0xFFu);
    m->regs[RM3100_REG_MX + 3 * axis + 2] = (uint8_t)((uint32_t)counts & 0xFFu);
  }
  m->drdy = 1;
  ++m->measurements;
}

void rm3100_model_advance(rm3100_model_t* m, uint32_t now_us) {
  const uint32_t period = period_us(m);
  m->now_us = now_us;
  if ((m->regs[RM3100_REG_CMM] & RM3100_CMM_CONTINUOUS_XYZ) != RM3100_CMM_CONTINUOUS_XYZ ||
      period == 0)
    return;
  if ((int32_t)(now_us - m->next_measurement_us) >= 0) {
    measure(m);
    /* One result register set: measurements due meanwhile overwrite it (the latest counts). */
    m->next_measurement_us += period * (1u + (now_us - m->next_measurement_us) / period);
  }
}

int rm3100_model_drdy(const rm3100_model_t* m) {
  return m->drdy;
}

static uint8_t read_reg(rm3100_model_t* m, uint8_t address) {
  if (address == RM3100_REG_STATUS)
    return m->drdy ? RM3100_STATUS_DRDY : 0u;
  if (address >= RM3100_REG_MX && address <= RM3100_REG_MZ + 2u)
    m->drdy = 0; /* reading the results clears DRDY */
  return address < sizeof m->regs ? m->regs[address] : 0u;
}

static void write_reg(rm3100_model_t* m, uint8_t address, uint8_t value) {
  const int writable = address == RM3100_REG_POLL || address == RM3100_REG_CMM ||
                       (address >= RM3100_REG_CCX && address <= RM3100_REG_CCZ + 1u) ||
                       address == RM3100_REG_TMRC;
  if (!writable || address == m->ignore_writes_to)
    return;
  m->regs[address] = value;
  if (address == RM3100_REG_CMM) { /* (re)starts continuous mode: first result one period on */
    m->drdy = 0;
    m->next_measurement_us = m->now_us + period_us(m);
  }
}

void rm3100_model_spi(rm3100_model_t* m, const uint8_t* tx, uint8_t* rx, size_t n) {
  uint8_t address;
  size_t i;
  if (m->absent || n == 0) {
    if (rx)
      memset(rx, 0xFF, n);
    return;
  }
  address = (uint8_t)(tx[0] & 0x7Fu);
  if (rx)
    rx[0] = 0;
  for (i = 1; i < n; ++i, ++address) {
    const uint8_t out = (tx[0] & RM3100_READ_BIT) ? read_reg(m, address) : 0u;
    if (!(tx[0] & RM3100_READ_BIT))
      write_reg(m, address, tx[i]);
    if (rx)
      rx[i] = out;
  }
}
