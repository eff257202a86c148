/* The SINS reference firmware core: reads the ADIS16470 and the RM3100 through the HAL, streams
 * IMU16/IMU32 and MAG frames (docs/protocol.md), answers the host's commands and reports faults
 * in DEVICE_INFO. Portable C99, no heap, no OS: the port calls sins_fw_init() once,
 * sins_fw_imu_data_ready() on each DR rising edge (interrupt) and sins_fw_poll() in its loop. */
#ifndef SINS_FW_H
#define SINS_FW_H

#include "adis16470.h"
#include "rm3100.h"
#include "sins_fw_hal.h"
#include "sins_wire_rx.h"
#include "tx_ring.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SINS_FW_VERSION_MAJOR 1
#define SINS_FW_VERSION_MINOR 0
#define SINS_FW_VERSION_PATCH 0

#define SINS_FW_INFO_PERIOD_US 1000000u  /* unsolicited DEVICE_INFO once a second */
#define SINS_FW_STALL_TIMEOUT_US 100000u /* no DR edge for this long: IMU_STALLED */

/* Start-up settings; SET_RATES changes them at run time. */
typedef struct {
  uint32_t device_serial;
  uint16_t dec_rate;    /* ADIS16470 DEC_RATE: 0 = 2000 Hz */
  int imu32;            /* 1: IMU32 frames */
  uint16_t cycle_count; /* RM3100 */
  float mag_rate_hz;    /* requested; TMRC nearest */
  uint16_t filt_ctrl;   /* ADIS16470 Bartlett filter */
  /* Board mounting: MAG axis i = sign(v) * RM3100 axis |v| (1 = X, 2 = Y, 3 = Z) for
   * v = mag_axes[i], so that MAG frames are parallel to the IMU axes. {1, 2, 3}: as soldered. */
  int8_t mag_axes[3];
} sins_fw_config_t;

void sins_fw_default_config(sins_fw_config_t* config);

/* What the firmware counts; the ports print it on their console. Frames are counted when queued
 * whole; a frame refused by a full ring is tx_dropped instead. */
typedef struct {
  uint32_t imu_frames, mag_frames, info_frames, ack_frames, calibration_frames;
  uint32_t tx_dropped;            /* frames not sent: transmit ring full */
  uint32_t burst_checksum_errors; /* bursts discarded */
  uint32_t missed_samples;        /* DATA_CNTR steps > 1: samples the firmware did not read */
  uint32_t diag_stat_errors;      /* bursts with DIAG_STAT != 0 (sent, bits passed through) */
  uint32_t drdy_timeouts;         /* times the DR pin stopped pulsing */
  uint32_t commands;              /* command frames received */
  uint32_t rx_crc_errors;         /* damaged command frames */
  uint32_t last_sample_t_us;      /* t_us of the last IMU or MAG frame queued */
} sins_fw_stats_t;

typedef struct {
  const sins_fw_hal_t* hal;
  sins_fw_config_t config;
  adis16470_t imu;
  rm3100_t mag;
  uint8_t flags; /* SINS_WIRE_INFO_FLAG_*: width, calibration stored, faults */
  sins_wire_calibration_t calibration;
  sins_wire_rx_t rx;
  sins_fw_tx_ring_t tx;
  sins_fw_stats_t stats;
  /* Set by the DR interrupt, read by the loop. */
  volatile uint32_t drdy_count;
  volatile uint32_t drdy_t_us;
  uint32_t drdy_served;
  uint32_t last_drdy_us;
  uint16_t last_data_cntr;
  int have_data_cntr;
  uint32_t last_info_us;
  /* The last state-changing command, so that a repeat (host retry) is answered, not reapplied. */
  uint8_t last_cmd_type;
  uint16_t last_cmd_seq;
  sins_wire_ack_t last_ack;
} sins_fw_t;

/* Resets and configures both sensors, loads the stored calibration, queues DEVICE_INFO. */
void sins_fw_init(sins_fw_t* fw, const sins_fw_hal_t* hal, const sins_fw_config_t* config);

/* From the DR interrupt (rising edge): t_us = the edge's micros(). */
void sins_fw_imu_data_ready(sins_fw_t* fw, uint32_t t_us);

/* One pass of the main loop: commands, IMU burst, magnetometer, faults, transmit. */
void sins_fw_poll(sins_fw_t* fw);

/* The DEVICE_INFO the firmware would send now. */
void sins_fw_device_info(const sins_fw_t* fw, uint16_t request_seq, sins_wire_device_info_t* info);

#ifdef __cplusplus
}
#endif

#endif /* SINS_FW_H */
