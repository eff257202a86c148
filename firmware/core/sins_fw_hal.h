/* The firmware's only view of the board: every port (Arduino, bare-metal Cortex-M, the host
 * tests' fake board) fills one of these. All calls are non-blocking except delay_us. */
#ifndef SINS_FW_HAL_H
#define SINS_FW_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Chip selects on the SPI bus. ADIS16470: SPI mode 3, <= 2 MHz (<= 1 MHz for the burst);
 * RM3100: SPI mode 0 (or 3), <= 1 MHz. The port sets mode and clock per device. */
typedef enum { SINS_FW_SPI_IMU = 0, SINS_FW_SPI_MAG = 1 } sins_fw_spi_device_t;

typedef struct {
  void* ctx; /* passed back to every call */
  /* One SPI transaction: asserts the device's chip select, exchanges n bytes full duplex (tx[i]
   * out while rx[i] comes in; rx may be NULL), releases chip select. */
  void (*spi_transfer)(void* ctx, sins_fw_spi_device_t device, const uint8_t* tx, uint8_t* rx,
                       size_t n);
  /* Level of the RM3100 DRDY pin: 1 while a measurement is ready. (The ADIS16470 DR pin is an
   * edge: the port's interrupt calls sins_fw_imu_data_ready().) */
  int (*mag_drdy)(void* ctx);
  /* Free-running microsecond counter, wraps at 2^32. */
  uint32_t (*micros)(void* ctx);
  /* Busy wait (SPI stall times, sensor reset). */
  void (*delay_us)(void* ctx, uint32_t us);
  /* Hands up to n bytes to the UART; returns how many it took (0 when its FIFO is full). */
  size_t (*uart_write)(void* ctx, const uint8_t* data, size_t n);
  /* Up to cap received bytes; returns how many. */
  size_t (*uart_read)(void* ctx, uint8_t* data, size_t cap);
  /* Non-volatile storage of one small record (flash page, EEPROM). 0 = success. */
  int (*store)(void* ctx, const uint8_t* data, size_t n);
  int (*load)(void* ctx, uint8_t* data, size_t n);
} sins_fw_hal_t;

#ifdef __cplusplus
}
#endif

#endif /* SINS_FW_HAL_H */
