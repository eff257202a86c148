/* The sensors' input in the QEMU port: a sins-sim wire stream (IMU32 at 2000 Hz and MAG frames)
 * that QEMU's loader puts at MOTION_ADDR. The IMU model gets the sample of its sensor time, the
 * RM3100 model the latest field; past the end the last values hold. */
#ifndef MOTION_FEED_H
#define MOTION_FEED_H

#include "sensor_board.h"

#define MOTION_ADDR 0x21000000u
#define MOTION_MAX_BYTES (16u << 20)

typedef struct {
  const uint8_t* next; /* next frame */
  const uint8_t* end;
  uint32_t imu_index;  /* IMU frames consumed */
  uint32_t first_t_us; /* stream's first stamp = sensor time 0 */
  int have_first;
  int32_t gyro32[3], accel32[3];
  int16_t temp_out;
  uint32_t imu_t_us; /* stamp of the current IMU frame */
  float field_uT[3];
} motion_feed_t;

void motion_feed_init(motion_feed_t* feed, const uint8_t* data, uint32_t max_bytes);
sensor_feed_t motion_feed_callbacks(motion_feed_t* feed);

#endif /* MOTION_FEED_H */
