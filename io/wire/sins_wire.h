/* SINS wire protocol v1: the binary frames between the MCU and the host. Plain C99, no allocation,
 * no floating-point maths (floats are only copied): firmware, the simulator and the host decoder
 * all use this one header, so encoder and decoder cannot drift apart. docs/protocol.md is the
 * reference for firmware authors.
 *
 * Frame (every multi-byte field little endian):
 *   offset 0  uint8  sync0   = 0xA5
 *   offset 1  uint8  sync1   = 0x5A
 *   offset 2  uint8  version = 1
 *   offset 3  uint8  type    (SINS_WIRE_TYPE_*)
 *   offset 4  uint16 length  = payload bytes (0..SINS_WIRE_MAX_PAYLOAD)
 *   offset 6  payload[length]
 *   offset 6+length uint32 CRC-32 (sins_crc.h) over bytes 0 .. 5+length, i.e. sync, version,
 *                         type, length and payload; the CRC itself is not included.
 */
#ifndef SINS_WIRE_H
#define SINS_WIRE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* Self-contained pair: copy sins_wire.h and sins_crc.h side by side into any C project. */
#include "sins_crc.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SINS_WIRE_SYNC0 0xA5u
#define SINS_WIRE_SYNC1 0x5Au
#define SINS_WIRE_VERSION 1u
#define SINS_WIRE_HEADER_SIZE 6u
#define SINS_WIRE_CRC_SIZE 4u
#define SINS_WIRE_OVERHEAD (SINS_WIRE_HEADER_SIZE + SINS_WIRE_CRC_SIZE)
/* Largest payload a receiver accepts (also for types it does not know). */
#define SINS_WIRE_MAX_PAYLOAD 255u
#define SINS_WIRE_MAX_FRAME (SINS_WIRE_OVERHEAD + SINS_WIRE_MAX_PAYLOAD)

/* Frame types. 0x0_: samples (device to host), 0x1_: replies (device to host),
 * 0x2_: commands (host to device). */
enum {
  SINS_WIRE_TYPE_IMU16 = 0x01,        /* ADIS16470 16-bit burst */
  SINS_WIRE_TYPE_IMU32 = 0x02,        /* ADIS16470 32-bit burst */
  SINS_WIRE_TYPE_MAG = 0x03,          /* RM3100 measurement */
  SINS_WIRE_TYPE_DEVICE_INFO = 0x10,  /* reply to REQUEST_INFO, or unsolicited at boot */
  SINS_WIRE_TYPE_CALIBRATION = 0x11,  /* reply to READ_CALIBRATION */
  SINS_WIRE_TYPE_ACK = 0x12,          /* status of a command (status 0 = ACK, else NAK) */
  SINS_WIRE_TYPE_REQUEST_INFO = 0x20, /* host asks for DEVICE_INFO */
  SINS_WIRE_TYPE_SET_RATES = 0x21,
  SINS_WIRE_TYPE_UPLOAD_CALIBRATION = 0x22,
  SINS_WIRE_TYPE_READ_CALIBRATION = 0x23
};

/* Payload lengths of the known types: a frame of a known type with another length is rejected. */
#define SINS_WIRE_LEN_IMU16 22u
#define SINS_WIRE_LEN_IMU32 34u
#define SINS_WIRE_LEN_MAG 15u
#define SINS_WIRE_LEN_DEVICE_INFO 46u
#define SINS_WIRE_LEN_CALIBRATION 52u
#define SINS_WIRE_LEN_ACK 6u
#define SINS_WIRE_LEN_REQUEST_INFO 2u
#define SINS_WIRE_LEN_SET_RATES 14u
#define SINS_WIRE_LEN_UPLOAD_CALIBRATION 52u
#define SINS_WIRE_LEN_READ_CALIBRATION 2u

/* Expected payload length of a known type; -1 for an unknown type. */
static inline int sins_wire_payload_length(uint8_t type) {
  switch (type) {
    case SINS_WIRE_TYPE_IMU16:
      return (int)SINS_WIRE_LEN_IMU16;
    case SINS_WIRE_TYPE_IMU32:
      return (int)SINS_WIRE_LEN_IMU32;
    case SINS_WIRE_TYPE_MAG:
      return (int)SINS_WIRE_LEN_MAG;
    case SINS_WIRE_TYPE_DEVICE_INFO:
      return (int)SINS_WIRE_LEN_DEVICE_INFO;
    case SINS_WIRE_TYPE_CALIBRATION:
      return (int)SINS_WIRE_LEN_CALIBRATION;
    case SINS_WIRE_TYPE_ACK:
      return (int)SINS_WIRE_LEN_ACK;
    case SINS_WIRE_TYPE_REQUEST_INFO:
      return (int)SINS_WIRE_LEN_REQUEST_INFO;
    case SINS_WIRE_TYPE_SET_RATES:
      return (int)SINS_WIRE_LEN_SET_RATES;
    case SINS_WIRE_TYPE_UPLOAD_CALIBRATION:
      return (int)SINS_WIRE_LEN_UPLOAD_CALIBRATION;
    case SINS_WIRE_TYPE_READ_CALIBRATION:
      return (int)SINS_WIRE_LEN_READ_CALIBRATION;
    default:
      return -1;
  }
}

/* ACK status codes. */
enum {
  SINS_WIRE_STATUS_OK = 0,            /* ACK: command carried out */
  SINS_WIRE_STATUS_BAD_ARGUMENT = 1,  /* NAK: a field is out of range (e.g. unsupported rate) */
  SINS_WIRE_STATUS_UNSUPPORTED = 2,   /* NAK: command type not implemented */
  SINS_WIRE_STATUS_BUSY = 3,          /* NAK: try again later */
  SINS_WIRE_STATUS_STORAGE_ERROR = 4, /* NAK: writing the calibration to flash failed */
  SINS_WIRE_STATUS_DEVICE_ERROR = 5   /* NAK: a sensor did not take a setting (detail: register) */
};

/* DEVICE_INFO flags. */
#define SINS_WIRE_INFO_FLAG_IMU32 0x01u      /* IMU samples are sent as IMU32 frames */
#define SINS_WIRE_INFO_FLAG_CALIBRATED 0x02u /* a calibration is stored on the device */
/* Fault flags (docs/firmware.md, "Fault reporting"): set while the fault lasts. */
#define SINS_WIRE_INFO_FLAG_IMU_MISSING 0x04u  /* ADIS16470 PROD_ID wrong: no IMU frames */
#define SINS_WIRE_INFO_FLAG_MAG_MISSING 0x08u  /* RM3100 REVID wrong: no MAG frames */
#define SINS_WIRE_INFO_FLAG_IMU_STALLED 0x10u  /* no ADIS16470 data-ready pulse for 100 ms */
#define SINS_WIRE_INFO_FLAG_CONFIG_ERROR 0x20u /* a configuration register did not read back */

/* Scale factors of the sample frames (ADIS16470 and RM3100 datasheets). The host converts with
 * the same numbers (core/device/adis16470.hpp, rm3100.hpp; a test checks that they agree). */
#define SINS_WIRE_IMU16_GYRO_LSB_PER_DEG_S 10.0f /* 0.1 deg/s per LSB */
#define SINS_WIRE_IMU16_ACCEL_LSB_PER_G 800.0f   /* 1.25 mg per LSB */
#define SINS_WIRE_IMU32_GYRO_LSB_PER_DEG_S 655360.0f
#define SINS_WIRE_IMU32_ACCEL_LSB_PER_G 52428800.0f
#define SINS_WIRE_ADIS16470_GYRO_RANGE_DEG_S 2000.0f
#define SINS_WIRE_ADIS16470_ACCEL_RANGE_G 40.0f
#define SINS_WIRE_ADIS16470_PROD_ID 0x4056u
#define SINS_WIRE_RM3100_REVID 0x22u

/* RM3100 gain in LSB per microtesla for a cycle count; 0 for a count the datasheet does not list
 * (the host rejects such MAG frames). */
static inline float sins_wire_rm3100_gain(uint16_t cycle_count) {
  switch (cycle_count) {
    case 50:
      return 20.0f;
    case 100:
      return 38.0f;
    case 200:
      return 75.0f;
    case 300:
      return 113.0f;
    case 400:
      return 150.0f;
    default:
      return 0.0f;
  }
}

/* CALIBRATION reply status. */
#define SINS_WIRE_CAL_VALID 0u /* the values are the stored calibration */
#define SINS_WIRE_CAL_NONE 1u  /* nothing stored: values are identity / zero */

/* ---- Payload structures (host memory layout, not the wire layout: use the encoders) ---- */

/* One ADIS16470 burst. IMU16: gyro/accel hold the 16-bit words (-32768..32767);
 * IMU32: the 32-bit values (X_GYRO_OUT << 16 | X_GYRO_LOW). */
typedef struct {
  uint32_t t_us;      /* MCU time stamp of the data-ready edge, microseconds, wraps at 2^32 */
  uint16_t diag_stat; /* DIAG_STAT */
  int32_t gyro[3];    /* X/Y/Z_GYRO_OUT */
  int32_t accel[3];   /* X/Y/Z_ACCL_OUT */
  int16_t temp_out;   /* TEMP_OUT, 0.1 degC per LSB, 0 = 25 degC */
  uint16_t data_cntr; /* DATA_CNTR */
} sins_wire_imu_t;

/* One RM3100 measurement: 24-bit two's-complement counts (sent as 3 bytes each). */
typedef struct {
  uint32_t t_us;        /* MCU time stamp (same clock as the IMU), microseconds */
  int32_t counts[3];    /* X/Y/Z, -8388608..8388607 */
  uint16_t cycle_count; /* CCX = CCY = CCZ the measurement was taken with (sets the gain) */
} sins_wire_mag_t;

typedef struct {
  uint16_t request_seq; /* seq of the REQUEST_INFO answered; 0 when sent unsolicited */
  uint8_t fw_major, fw_minor, fw_patch;
  uint8_t flags;            /* SINS_WIRE_INFO_FLAG_* */
  uint16_t imu_prod_id;     /* ADIS16470 PROD_ID register (0x4056 = 16470) */
  uint8_t mag_revid;        /* RM3100 REVID register (0x22) */
  uint8_t reserved;         /* 0 */
  uint32_t device_serial;   /* MCU unique id / board serial */
  float imu_rate_hz;        /* IMU output data rate */
  float mag_rate_hz;        /* magnetometer rate */
  float gyro_range_deg_s;   /* +- full scale */
  float accel_range_g;      /* +- full scale */
  float gyro_lsb_per_deg_s; /* scale of the words sent (10 for IMU16, 655360 for IMU32) */
  float accel_lsb_per_g;    /* scale of the words sent (800 for IMU16, 52428800 for IMU32) */
  float mag_lsb_per_uT;     /* RM3100 gain at the current cycle count */
  uint16_t mag_cycle_count;
  uint16_t imu_dec_rate; /* ADIS16470 DEC_RATE register */
} sins_wire_device_info_t;

/* Magnetometer calibration: m_cal_uT = soft_iron * (m_raw_uT - hard_iron_uT). */
typedef struct {
  float hard_iron_uT[3];
  float soft_iron[9]; /* 3x3, row major */
} sins_wire_calibration_t;

typedef struct {
  uint16_t seq;     /* sequence number of the command answered */
  uint8_t cmd_type; /* type of the command answered */
  uint8_t status;   /* SINS_WIRE_STATUS_* */
  uint16_t detail;  /* command-specific extra information, 0 if none */
} sins_wire_ack_t;

typedef struct {
  uint16_t seq;
  float imu_rate_hz; /* requested; the device picks the nearest supported rate (see DEVICE_INFO) */
  float mag_rate_hz;
  uint16_t mag_cycle_count; /* 50, 100, 200, 300 or 400 */
  uint8_t imu_wide32;       /* 1: send IMU32 frames, 0: IMU16 */
  uint8_t reserved;         /* 0 */
} sins_wire_set_rates_t;

/* ---- Field helpers ---- */

static inline void sins_put_f32le(uint8_t* p, float v) {
  uint32_t u;
  memcpy(&u, &v, 4);
  sins_put_u32le(p, u);
}
static inline float sins_get_f32le(const uint8_t* p) {
  uint32_t u = sins_get_u32le(p);
  float v;
  memcpy(&v, &u, 4);
  return v;
}
static inline void sins_put_i24le(uint8_t* p, int32_t v) {
  uint32_t u = (uint32_t)v;
  p[0] = (uint8_t)(u & 0xFFu);
  p[1] = (uint8_t)((u >> 8) & 0xFFu);
  p[2] = (uint8_t)((u >> 16) & 0xFFu);
}
static inline int32_t sins_get_i24le(const uint8_t* p) {
  uint32_t u = (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16);
  return (u & 0x800000u) ? (int32_t)(u | 0xFF000000u) : (int32_t)u;
}

/* ---- Framing ---- */

/* Writes header and CRC around a payload already placed at buf + SINS_WIRE_HEADER_SIZE.
 * Returns the frame size. */
static inline size_t sins_wire_finish_frame(uint8_t* buf, uint8_t type, uint16_t payload_len) {
  buf[0] = (uint8_t)SINS_WIRE_SYNC0;
  buf[1] = (uint8_t)SINS_WIRE_SYNC1;
  buf[2] = (uint8_t)SINS_WIRE_VERSION;
  buf[3] = type;
  sins_put_u16le(buf + 4, payload_len);
  sins_put_u32le(buf + SINS_WIRE_HEADER_SIZE + payload_len,
                 sins_crc32(buf, SINS_WIRE_HEADER_SIZE + (size_t)payload_len));
  return SINS_WIRE_OVERHEAD + (size_t)payload_len;
}

/* Every encoder writes one whole frame into buf (capacity cap bytes) and returns its size, or 0
 * if cap is too small (nothing useful is written then). */

static inline size_t sins_wire_encode_imu16(uint8_t* buf, size_t cap, const sins_wire_imu_t* s) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  int i;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_IMU16)
    return 0;
  sins_put_u32le(p + 0, s->t_us);
  sins_put_u16le(p + 4, s->diag_stat);
  for (i = 0; i < 3; ++i)
    sins_put_u16le(p + 6 + 2 * i, (uint16_t)(int16_t)s->gyro[i]);
  for (i = 0; i < 3; ++i)
    sins_put_u16le(p + 12 + 2 * i, (uint16_t)(int16_t)s->accel[i]);
  sins_put_u16le(p + 18, (uint16_t)s->temp_out);
  sins_put_u16le(p + 20, s->data_cntr);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_IMU16, SINS_WIRE_LEN_IMU16);
}

static inline size_t sins_wire_encode_imu32(uint8_t* buf, size_t cap, const sins_wire_imu_t* s) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  int i;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_IMU32)
    return 0;
  sins_put_u32le(p + 0, s->t_us);
  sins_put_u16le(p + 4, s->diag_stat);
  for (i = 0; i < 3; ++i)
    sins_put_u32le(p + 6 + 4 * i, (uint32_t)s->gyro[i]);
  for (i = 0; i < 3; ++i)
    sins_put_u32le(p + 18 + 4 * i, (uint32_t)s->accel[i]);
  sins_put_u16le(p + 30, (uint16_t)s->temp_out);
  sins_put_u16le(p + 32, s->data_cntr);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_IMU32, SINS_WIRE_LEN_IMU32);
}

static inline size_t sins_wire_encode_mag(uint8_t* buf, size_t cap, const sins_wire_mag_t* s) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  int i;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_MAG)
    return 0;
  sins_put_u32le(p + 0, s->t_us);
  for (i = 0; i < 3; ++i)
    sins_put_i24le(p + 4 + 3 * i, s->counts[i]);
  sins_put_u16le(p + 13, s->cycle_count);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_MAG, SINS_WIRE_LEN_MAG);
}

static inline size_t sins_wire_encode_device_info(uint8_t* buf, size_t cap,
                                                  const sins_wire_device_info_t* s) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_DEVICE_INFO)
    return 0;
  sins_put_u16le(p + 0, s->request_seq);
  p[2] = s->fw_major;
  p[3] = s->fw_minor;
  p[4] = s->fw_patch;
  p[5] = s->flags;
  sins_put_u16le(p + 6, s->imu_prod_id);
  p[8] = s->mag_revid;
  p[9] = s->reserved;
  sins_put_u32le(p + 10, s->device_serial);
  sins_put_f32le(p + 14, s->imu_rate_hz);
  sins_put_f32le(p + 18, s->mag_rate_hz);
  sins_put_f32le(p + 22, s->gyro_range_deg_s);
  sins_put_f32le(p + 26, s->accel_range_g);
  sins_put_f32le(p + 30, s->gyro_lsb_per_deg_s);
  sins_put_f32le(p + 34, s->accel_lsb_per_g);
  sins_put_f32le(p + 38, s->mag_lsb_per_uT);
  sins_put_u16le(p + 42, s->mag_cycle_count);
  sins_put_u16le(p + 44, s->imu_dec_rate);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_DEVICE_INFO, SINS_WIRE_LEN_DEVICE_INFO);
}

static inline void sins_wire_put_calibration_(uint8_t* p, const sins_wire_calibration_t* c) {
  int i;
  for (i = 0; i < 3; ++i)
    sins_put_f32le(p + 4 * i, c->hard_iron_uT[i]);
  for (i = 0; i < 9; ++i)
    sins_put_f32le(p + 12 + 4 * i, c->soft_iron[i]);
}

/* CALIBRATION reply: request_seq (of READ_CALIBRATION, 0 if unsolicited), status SINS_WIRE_CAL_*.
 */
static inline size_t sins_wire_encode_calibration(uint8_t* buf, size_t cap, uint16_t request_seq,
                                                  uint16_t status,
                                                  const sins_wire_calibration_t* c) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_CALIBRATION)
    return 0;
  sins_put_u16le(p + 0, request_seq);
  sins_put_u16le(p + 2, status);
  sins_wire_put_calibration_(p + 4, c);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_CALIBRATION, SINS_WIRE_LEN_CALIBRATION);
}

static inline size_t sins_wire_encode_ack(uint8_t* buf, size_t cap, const sins_wire_ack_t* a) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_ACK)
    return 0;
  sins_put_u16le(p + 0, a->seq);
  p[2] = a->cmd_type;
  p[3] = a->status;
  sins_put_u16le(p + 4, a->detail);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_ACK, SINS_WIRE_LEN_ACK);
}

/* REQUEST_INFO and READ_CALIBRATION carry only the command's sequence number. */
static inline size_t sins_wire_encode_simple_command(uint8_t* buf, size_t cap, uint8_t type,
                                                     uint16_t seq) {
  if (cap < SINS_WIRE_OVERHEAD + 2u)
    return 0;
  sins_put_u16le(buf + SINS_WIRE_HEADER_SIZE, seq);
  return sins_wire_finish_frame(buf, type, 2u);
}
static inline size_t sins_wire_encode_request_info(uint8_t* buf, size_t cap, uint16_t seq) {
  return sins_wire_encode_simple_command(buf, cap, SINS_WIRE_TYPE_REQUEST_INFO, seq);
}
static inline size_t sins_wire_encode_read_calibration(uint8_t* buf, size_t cap, uint16_t seq) {
  return sins_wire_encode_simple_command(buf, cap, SINS_WIRE_TYPE_READ_CALIBRATION, seq);
}

static inline size_t sins_wire_encode_set_rates(uint8_t* buf, size_t cap,
                                                const sins_wire_set_rates_t* s) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_SET_RATES)
    return 0;
  sins_put_u16le(p + 0, s->seq);
  sins_put_f32le(p + 2, s->imu_rate_hz);
  sins_put_f32le(p + 6, s->mag_rate_hz);
  sins_put_u16le(p + 10, s->mag_cycle_count);
  p[12] = s->imu_wide32;
  p[13] = s->reserved;
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_SET_RATES, SINS_WIRE_LEN_SET_RATES);
}

static inline size_t sins_wire_encode_upload_calibration(uint8_t* buf, size_t cap, uint16_t seq,
                                                         const sins_wire_calibration_t* c) {
  uint8_t* p = buf + SINS_WIRE_HEADER_SIZE;
  if (cap < SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_UPLOAD_CALIBRATION)
    return 0;
  sins_put_u16le(p + 0, seq);
  sins_put_u16le(p + 2, 0u); /* reserved */
  sins_wire_put_calibration_(p + 4, c);
  return sins_wire_finish_frame(buf, SINS_WIRE_TYPE_UPLOAD_CALIBRATION,
                                SINS_WIRE_LEN_UPLOAD_CALIBRATION);
}

/* ---- Payload parsers (for a payload whose frame passed the CRC and length checks) ---- */

static inline void sins_wire_parse_imu16(const uint8_t* p, sins_wire_imu_t* s) {
  int i;
  s->t_us = sins_get_u32le(p + 0);
  s->diag_stat = sins_get_u16le(p + 4);
  for (i = 0; i < 3; ++i)
    s->gyro[i] = (int16_t)sins_get_u16le(p + 6 + 2 * i);
  for (i = 0; i < 3; ++i)
    s->accel[i] = (int16_t)sins_get_u16le(p + 12 + 2 * i);
  s->temp_out = (int16_t)sins_get_u16le(p + 18);
  s->data_cntr = sins_get_u16le(p + 20);
}

static inline void sins_wire_parse_imu32(const uint8_t* p, sins_wire_imu_t* s) {
  int i;
  s->t_us = sins_get_u32le(p + 0);
  s->diag_stat = sins_get_u16le(p + 4);
  for (i = 0; i < 3; ++i)
    s->gyro[i] = (int32_t)sins_get_u32le(p + 6 + 4 * i);
  for (i = 0; i < 3; ++i)
    s->accel[i] = (int32_t)sins_get_u32le(p + 18 + 4 * i);
  s->temp_out = (int16_t)sins_get_u16le(p + 30);
  s->data_cntr = sins_get_u16le(p + 32);
}

static inline void sins_wire_parse_mag(const uint8_t* p, sins_wire_mag_t* s) {
  int i;
  s->t_us = sins_get_u32le(p + 0);
  for (i = 0; i < 3; ++i)
    s->counts[i] = sins_get_i24le(p + 4 + 3 * i);
  s->cycle_count = sins_get_u16le(p + 13);
}

static inline void sins_wire_parse_device_info(const uint8_t* p, sins_wire_device_info_t* s) {
  s->request_seq = sins_get_u16le(p + 0);
  s->fw_major = p[2];
  s->fw_minor = p[3];
  s->fw_patch = p[4];
  s->flags = p[5];
  s->imu_prod_id = sins_get_u16le(p + 6);
  s->mag_revid = p[8];
  s->reserved = p[9];
  s->device_serial = sins_get_u32le(p + 10);
  s->imu_rate_hz = sins_get_f32le(p + 14);
  s->mag_rate_hz = sins_get_f32le(p + 18);
  s->gyro_range_deg_s = sins_get_f32le(p + 22);
  s->accel_range_g = sins_get_f32le(p + 26);
  s->gyro_lsb_per_deg_s = sins_get_f32le(p + 30);
  s->accel_lsb_per_g = sins_get_f32le(p + 34);
  s->mag_lsb_per_uT = sins_get_f32le(p + 38);
  s->mag_cycle_count = sins_get_u16le(p + 42);
  s->imu_dec_rate = sins_get_u16le(p + 44);
}

/* Calibration body of CALIBRATION and UPLOAD_CALIBRATION payloads (starts at payload offset 4). */
static inline void sins_wire_parse_calibration_body(const uint8_t* p, sins_wire_calibration_t* c) {
  int i;
  for (i = 0; i < 3; ++i)
    c->hard_iron_uT[i] = sins_get_f32le(p + 4 + 4 * i);
  for (i = 0; i < 9; ++i)
    c->soft_iron[i] = sins_get_f32le(p + 16 + 4 * i);
}

static inline void sins_wire_parse_ack(const uint8_t* p, sins_wire_ack_t* a) {
  a->seq = sins_get_u16le(p + 0);
  a->cmd_type = p[2];
  a->status = p[3];
  a->detail = sins_get_u16le(p + 4);
}

static inline void sins_wire_parse_set_rates(const uint8_t* p, sins_wire_set_rates_t* s) {
  s->seq = sins_get_u16le(p + 0);
  s->imu_rate_hz = sins_get_f32le(p + 2);
  s->mag_rate_hz = sins_get_f32le(p + 6);
  s->mag_cycle_count = sins_get_u16le(p + 10);
  s->imu_wide32 = p[12];
  s->reserved = p[13];
}

#ifdef __cplusplus
}
#endif

#endif /* SINS_WIRE_H */
