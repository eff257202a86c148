/* The two sensor models wired as on the board: chip selects, the ADIS16470's 2000 SPS internal
 * clock and DR pin, the RM3100's DRDY pin, both fed by a motion source (the simulator's samples).
 * The host tests' fake HAL and the QEMU port both drive the firmware through this. */
#ifndef SENSOR_BOARD_H
#define SENSOR_BOARD_H

#include "adis16470_model.h"
#include "rm3100_model.h"
#include "sins_fw_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  void* ctx;
  /* The IMU's internal sample at sensor time t_us, 32-bit units (655 360 LSB per deg/s,
   * 52 428 800 LSB per g) and TEMP_OUT. */
  void (*imu)(void* ctx, uint32_t t_us, int32_t gyro32[3], int32_t accel32[3], int16_t* temp_out);
  /* The magnetic field at t_us in the RM3100's axes, microtesla. */
  void (*field)(void* ctx, uint32_t t_us, float field_uT[3]);
} sensor_feed_t;

#define SENSOR_BOARD_TICK_US 500u /* 2000 SPS */

typedef struct {
  adis16470_model_t imu;
  rm3100_model_t mag;
  sensor_feed_t feed;
  uint32_t start_us; /* sensor time 0 */
  uint32_t next_tick_us;
  int dr_stuck; /* fault: the DR pin never pulses */
  uint32_t dr_edges;
} sensor_board_t;

void sensor_board_init(sensor_board_t* b, const sensor_feed_t* feed, uint32_t now_us);
/* Runs the internal samples and measurements due by now_us. Returns the number of DR rising
 * edges; *edge_us gets the time of the last one. */
unsigned sensor_board_advance(sensor_board_t* b, uint32_t now_us, uint32_t* edge_us);
void sensor_board_spi(sensor_board_t* b, sins_fw_spi_device_t device, const uint8_t* tx,
                      uint8_t* rx, size_t n);
int sensor_board_mag_drdy(const sensor_board_t* b);

#ifdef __cplusplus
}
#endif

#endif /* SENSOR_BOARD_H */
