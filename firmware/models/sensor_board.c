#include "sensor_board.h"

void sensor_board_init(sensor_board_t* b, const sensor_feed_t* feed, uint32_t now_us) {
  adis16470_model_init(&b->imu);
  rm3100_model_init(&b->mag);
  b->feed = *feed;
  b->start_us = now_us;
  b->next_tick_us = now_us + SENSOR_BOARD_TICK_US;
  b->dr_stuck = 0;
  b->dr_edges = 0;
}

unsigned sensor_board_advance(sensor_board_t* b, uint32_t now_us, uint32_t* edge_us) {
  unsigned edges = 0;
  while ((int32_t)(now_us - b->next_tick_us) >= 0) {
    const uint32_t t = b->next_tick_us;
    int32_t gyro[3], accel[3];
    int16_t temp = 0;
    float field[3];
    b->feed.imu(b->feed.ctx, t - b->start_us, gyro, accel, &temp);
    if (adis16470_model_sample(&b->imu, gyro, accel, temp) && !b->dr_stuck) {
      ++edges;
      *edge_us = t;
    }
    b->feed.field(b->feed.ctx, t - b->start_us, field);
    rm3100_model_set_field(&b->mag, field);
    rm3100_model_advance(&b->mag, t);
    b->next_tick_us += SENSOR_BOARD_TICK_US;
  }
  b->dr_edges += edges;
  return edges;
}

void sensor_board_spi(sensor_board_t* b, sins_fw_spi_device_t device, const uint8_t* tx,
                      uint8_t* rx, size_t n) {
  if (device == SINS_FW_SPI_IMU)
    adis16470_model_spi(&b->imu, tx, rx, n);
  else
    rm3100_model_spi(&b->mag, tx, rx, n);
}

int sensor_board_mag_drdy(const sensor_board_t* b) {
  return rm3100_model_drdy(&b->mag);
}
