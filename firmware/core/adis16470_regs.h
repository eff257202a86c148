/* ADIS16470 register map (datasheet Rev. C, table "User register memory map"): 16-bit registers
 * at even byte addresses, page 0 only. */
#ifndef ADIS16470_REGS_H
#define ADIS16470_REGS_H

#define ADIS16470_REG_DIAG_STAT 0x02u
#define ADIS16470_REG_X_GYRO_LOW 0x04u
#define ADIS16470_REG_X_GYRO_OUT 0x06u
#define ADIS16470_REG_Y_GYRO_LOW 0x08u
#define ADIS16470_REG_Y_GYRO_OUT 0x0Au
#define ADIS16470_REG_Z_GYRO_LOW 0x0Cu
#define ADIS16470_REG_Z_GYRO_OUT 0x0Eu
#define ADIS16470_REG_X_ACCL_LOW 0x10u
#define ADIS16470_REG_X_ACCL_OUT 0x12u
#define ADIS16470_REG_Y_ACCL_LOW 0x14u
#define ADIS16470_REG_Y_ACCL_OUT 0x16u
#define ADIS16470_REG_Z_ACCL_LOW 0x18u
#define ADIS16470_REG_Z_ACCL_OUT 0x1Au
#define ADIS16470_REG_TEMP_OUT 0x1Cu
#define ADIS16470_REG_TIME_STAMP 0x1Eu
#define ADIS16470_REG_DATA_CNTR 0x22u
#define ADIS16470_REG_XG_BIAS_LOW 0x40u /* 0x40 .. 0x5A: gyro and accel bias, 32-bit each */
#define ADIS16470_REG_ZA_BIAS_HIGH 0x5Au
#define ADIS16470_REG_FILT_CTRL 0x5Cu /* bits 2:0 Bartlett filter size, 2^N taps */
#define ADIS16470_REG_MSC_CTRL 0x60u
#define ADIS16470_REG_UP_SCALE 0x62u
#define ADIS16470_REG_DEC_RATE 0x64u /* ODR = 2000 SPS / (DEC_RATE + 1), 0 .. 1999 */
#define ADIS16470_REG_NULL_CNFG 0x66u
#define ADIS16470_REG_GLOB_CMD 0x68u
#define ADIS16470_REG_FIRM_REV 0x6Cu
#define ADIS16470_REG_FIRM_DM 0x6Eu
#define ADIS16470_REG_FIRM_Y 0x70u
#define ADIS16470_REG_PROD_ID 0x72u /* 0x4056 = 16470 */
#define ADIS16470_REG_SERIAL_NUM 0x74u
#define ADIS16470_REG_USER_SCR1 0x76u
#define ADIS16470_REG_USER_SCR2 0x78u
#define ADIS16470_REG_USER_SCR3 0x7Au
#define ADIS16470_REG_FLSHCNT_LOW 0x7Cu
#define ADIS16470_REG_FLSHCNT_HIGH 0x7Eu

/* MSC_CTRL bits (power-on value 0x00C1). */
#define ADIS16470_MSC_DR_POLARITY 0x0001u /* 1: DR active high (rising edge = new data) */
#define ADIS16470_MSC_SYNC_POLARITY 0x0002u
#define ADIS16470_MSC_POP 0x0040u       /* point of percussion alignment */
#define ADIS16470_MSC_LINEAR_G 0x0080u  /* linear-g compensation of the gyros */
#define ADIS16470_MSC_BURST_SEL 0x0100u /* 1: burst carries delta angle/velocity (not used) */
#define ADIS16470_MSC_BURST32 0x0200u   /* 1: 32-bit burst (LOW and OUT words) */
#define ADIS16470_MSC_CTRL_DEFAULT 0x00C1u

#define ADIS16470_GLOB_CMD_SOFTWARE_RESET 0x0080u

/* SPI protocol: 16-bit words, MSB first, mode 3. A read request (bit 15 = 0, address in bits
 * 14:8) returns the register in the NEXT word; a write (bit 15 = 1) sets one byte. */
#define ADIS16470_WRITE_BIT 0x80u
#define ADIS16470_BURST_CMD 0x6800u
#define ADIS16470_BURST16_WORDS 10u /* DIAG_STAT, 3 gyro, 3 accel, TEMP, DATA_CNTR, checksum */
#define ADIS16470_BURST32_WORDS 16u /* DIAG_STAT, 3x(LOW, OUT) gyro and accel, TEMP, CNTR, sum */

/* Timing (datasheet "Timing specifications"). */
#define ADIS16470_SCLK_MAX_HZ 2000000u
#define ADIS16470_BURST_SCLK_MAX_HZ 1000000u
#define ADIS16470_STALL_US 16u        /* chip select high between words */
#define ADIS16470_RESET_US 193000u    /* software reset to first data */
#define ADIS16470_POWER_ON_US 252000u /* power on to first data */
#define ADIS16470_INTERNAL_RATE_HZ 2000u

#endif /* ADIS16470_REGS_H */
