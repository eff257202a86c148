/* PNI RM3100 register map (datasheet "RM3100 register map"). SPI: first byte is the register
 * address, bit 7 set for a read; the address auto-increments over the following bytes. */
#ifndef RM3100_REGS_H
#define RM3100_REGS_H

#define RM3100_REG_POLL 0x00u /* single measurement: bits 4..6 = X, Y, Z */
#define RM3100_REG_CMM 0x01u  /* continuous measurement mode */
#define RM3100_REG_CCX                                                      \
  0x04u /* cycle counts, 16-bit big endian: CCX 04-05, CCY 06-07, CCZ 08-09 \
         */
#define RM3100_REG_CCY 0x06u
#define RM3100_REG_CCZ 0x08u
#define RM3100_REG_TMRC 0x0Bu /* continuous-mode rate */
#define RM3100_REG_MX 0x24u   /* results: 24-bit two's complement, big endian, MX MY MZ */
#define RM3100_REG_MY 0x27u
#define RM3100_REG_MZ 0x2Au
#define RM3100_REG_BIST 0x33u
#define RM3100_REG_STATUS 0x34u /* bit 7: DRDY */
#define RM3100_REG_HSHAKE 0x35u
#define RM3100_REG_REVID 0x36u /* 0x22 */

#define RM3100_READ_BIT 0x80u
#define RM3100_STATUS_DRDY 0x80u

/* CMM bits: START, DRDM = 2 (DRDY after all enabled axes), CMX/CMY/CMZ. */
#define RM3100_CMM_START 0x01u
#define RM3100_CMM_DRDM_ALL_AXES 0x08u
#define RM3100_CMM_X 0x10u
#define RM3100_CMM_Y 0x20u
#define RM3100_CMM_Z 0x40u
#define RM3100_CMM_CONTINUOUS_XYZ 0x79u

#define RM3100_TMRC_FASTEST 0x92u /* ~600 Hz; each step halves the rate, down to 0x9F */
#define RM3100_TMRC_SLOWEST 0x9Fu
#define RM3100_TMRC_DEFAULT 0x96u /* ~37 Hz */
#define RM3100_CYCLE_COUNT_DEFAULT 200u
#define RM3100_SCLK_MAX_HZ 1000000u

/* Continuous-mode rate set by TMRC (datasheet table "CMM update rates"), Hz; 0 if invalid. */
static inline float rm3100_tmrc_rate_hz(unsigned tmrc) {
  static const float kRates[14] = {600.0f, 300.0f, 150.0f, 75.0f, 37.0f, 18.0f, 9.0f,
                                   4.5f,   2.3f,   1.2f,   0.6f,  0.3f,  0.15f, 0.075f};
  if (tmrc < RM3100_TMRC_FASTEST || tmrc > RM3100_TMRC_SLOWEST)
    return 0.0f;
  return kRates[tmrc - RM3100_TMRC_FASTEST];
}

/* Highest 3-axis measurement rate a cycle count allows (datasheet, approximate), Hz: the
 * measurement itself takes about 1 / this. 0 for a cycle count the datasheet does not list. */
static inline float rm3100_max_rate_hz(unsigned cycle_count) {
  switch (cycle_count) {
    case 50:
      return 534.0f;
    case 100:
      return 284.0f;
    case 200:
      return 147.0f;
    case 300:
      return 98.0f;
    case 400:
      return 73.0f;
    default:
      return 0.0f;
  }
}

/* The rate continuous mode really runs at: TMRC's, unless the cycle count is too slow for it. */
static inline float rm3100_effective_rate_hz(unsigned tmrc, unsigned cycle_count) {
  const float timer = rm3100_tmrc_rate_hz(tmrc);
  const float limit = rm3100_max_rate_hz(cycle_count);
  return timer < limit ? timer : limit;
}

#endif /* RM3100_REGS_H */
