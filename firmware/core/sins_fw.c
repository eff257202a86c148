#include "sins_fw.h"

#include "calibration_store.h"

void sins_fw_default_config(sins_fw_config_t* config) {
  config->device_serial = 0;
  config->dec_rate = 0; /* 2000 Hz: IMU16 + MAG fits 921 600 baud (docs/protocol.md) */
  config->imu32 = 0;
  config->cycle_count = RM3100_CYCLE_COUNT_DEFAULT;
  config->mag_rate_hz = 75.0f;
  config->filt_ctrl = 0;
  config->mag_axes[0] = 1;
  config->mag_axes[1] = 2;
  config->mag_axes[2] = 3;
}

/* The counts in the IMU's axes (docs/protocol.md, MAG "Axes and sign"); an invalid map entry
 * passes its own axis through. */
static void mount_mag_axes(const int8_t axes[3], const int32_t sensor[3], int32_t out[3]) {
  int i;
  for (i = 0; i < 3; ++i) {
    const int v = axes[i];
    const int axis = v < 0 ? -v : v;
    if (axis < 1 || axis > 3)
      out[i] = sensor[i];
    else
      out[i] = v < 0 ? -sensor[axis - 1] : sensor[axis - 1];
  }
}

static uint32_t now_us(const sins_fw_t* fw) {
  return fw->hal->micros(fw->hal->ctx);
}

/* Queues one frame whole or counts it as dropped. */
static int queue(sins_fw_t* fw, const uint8_t* frame, size_t size, uint32_t* counter) {
  if (size == 0 || !sins_fw_tx_ring_put(&fw->tx, frame, size)) {
    ++fw->stats.tx_dropped;
    return 0;
  }
  ++*counter;
  return 1;
}

static float imu_rate_hz(uint16_t dec_rate) {
  return (float)ADIS16470_INTERNAL_RATE_HZ / (float)(dec_rate + 1u);
}

void sins_fw_device_info(const sins_fw_t* fw, uint16_t request_seq, sins_wire_device_info_t* info) {
  const int wide = fw->imu.burst32;
  memset(info, 0, sizeof *info);
  info->request_seq = request_seq;
  info->fw_major = SINS_FW_VERSION_MAJOR;
  info->fw_minor = SINS_FW_VERSION_MINOR;
  info->fw_patch = SINS_FW_VERSION_PATCH;
  info->flags = fw->flags;
  info->imu_prod_id = fw->imu.prod_id;
  info->mag_revid = fw->mag.revid;
  info->device_serial = fw->config.device_serial;
  info->imu_rate_hz = imu_rate_hz(fw->imu.dec_rate);
  info->mag_rate_hz = (fw->flags & SINS_WIRE_INFO_FLAG_MAG_MISSING)
                          ? 0.0f
                          : rm3100_effective_rate_hz(fw->mag.tmrc, fw->mag.cycle_count);
  info->gyro_range_deg_s = SINS_WIRE_ADIS16470_GYRO_RANGE_DEG_S;
  info->accel_range_g = SINS_WIRE_ADIS16470_ACCEL_RANGE_G;
  info->gyro_lsb_per_deg_s =
      wide ? SINS_WIRE_IMU32_GYRO_LSB_PER_DEG_S : SINS_WIRE_IMU16_GYRO_LSB_PER_DEG_S;
  info->accel_lsb_per_g = wide ? SINS_WIRE_IMU32_ACCEL_LSB_PER_G : SINS_WIRE_IMU16_ACCEL_LSB_PER_G;
  info->mag_lsb_per_uT = sins_wire_rm3100_gain(fw->mag.cycle_count);
  info->mag_cycle_count = fw->mag.cycle_count;
  info->imu_dec_rate = fw->imu.dec_rate;
}

static void send_info(sins_fw_t* fw, uint16_t request_seq) {
  uint8_t frame[SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_DEVICE_INFO];
  sins_wire_device_info_t info;
  sins_fw_device_info(fw, request_seq, &info);
  queue(fw, frame, sins_wire_encode_device_info(frame, sizeof frame, &info),
        &fw->stats.info_frames);
  fw->last_info_us = now_us(fw);
}

static void set_flag(sins_fw_t* fw, uint8_t flag, int on) {
  const uint8_t before = fw->flags;
  fw->flags = (uint8_t)(on ? (fw->flags | flag) : (fw->flags & ~flag));
  if (fw->flags != before)
    send_info(fw, 0); /* a fault appearing or clearing is worth telling at once */
}

/* Applies rates and width to the sensors. 0 or the address of the register that failed. */
static uint8_t apply_settings(sins_fw_t* fw, uint16_t dec_rate, int imu32, uint16_t cycle_count,
                              uint8_t tmrc) {
  uint8_t failed = 0;
  if (!(fw->flags & SINS_WIRE_INFO_FLAG_IMU_MISSING) &&
      adis16470_configure(&fw->imu, dec_rate, imu32, fw->config.filt_ctrl) != ADIS16470_OK)
    failed = fw->imu.failed_register;
  if (!failed && !(fw->flags & SINS_WIRE_INFO_FLAG_MAG_MISSING) &&
      rm3100_configure(&fw->mag, cycle_count, tmrc) != RM3100_OK)
    failed = fw->mag.failed_register;
  fw->flags =
      (uint8_t)((fw->flags & ~(SINS_WIRE_INFO_FLAG_IMU32 | SINS_WIRE_INFO_FLAG_CONFIG_ERROR)) |
                (fw->imu.burst32 ? SINS_WIRE_INFO_FLAG_IMU32 : 0u) |
                (failed ? SINS_WIRE_INFO_FLAG_CONFIG_ERROR : 0u));
  fw->have_data_cntr = 0;
  return failed;
}

void sins_fw_init(sins_fw_t* fw, const sins_fw_hal_t* hal, const sins_fw_config_t* config) {
  memset(fw, 0, sizeof *fw);
  fw->hal = hal;
  fw->config = *config;
  sins_wire_rx_init(&fw->rx);
  sins_fw_tx_ring_init(&fw->tx);
  if (adis16470_init(&fw->imu, hal) != ADIS16470_OK)
    fw->flags |= SINS_WIRE_INFO_FLAG_IMU_MISSING;
  if (rm3100_init(&fw->mag, hal) != RM3100_OK)
    fw->flags |= SINS_WIRE_INFO_FLAG_MAG_MISSING;
  apply_settings(fw, config->dec_rate, config->imu32, config->cycle_count,
                 rm3100_tmrc_for_rate(config->mag_rate_hz));
  if (sins_fw_calibration_load(hal, &fw->calibration))
    fw->flags |= SINS_WIRE_INFO_FLAG_CALIBRATED;
  fw->last_drdy_us = now_us(fw);
  send_info(fw, 0);
  sins_fw_tx_ring_drain(&fw->tx, hal);
}

void sins_fw_imu_data_ready(sins_fw_t* fw, uint32_t t_us) {
  fw->drdy_t_us = t_us;
  fw->drdy_count = fw->drdy_count + 1u;
}

/* ---- Samples ---- */

static void serve_imu(sins_fw_t* fw) {
  sins_wire_imu_t sample;
  uint8_t frame[SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_IMU32];
  size_t size;
  const uint32_t count = fw->drdy_count;
  if (count == fw->drdy_served)
    return;
  sample.t_us = fw->drdy_t_us;
  fw->drdy_served = count;
  fw->last_drdy_us = sample.t_us;
  set_flag(fw, SINS_WIRE_INFO_FLAG_IMU_STALLED, 0);
  if (fw->flags & SINS_WIRE_INFO_FLAG_IMU_MISSING)
    return;
  if (adis16470_read_burst(&fw->imu, &sample) != ADIS16470_OK) {
    ++fw->stats.burst_checksum_errors;
    return;
  }
  if (fw->have_data_cntr) {
    const uint16_t step = (uint16_t)(sample.data_cntr - fw->last_data_cntr);
    if (step > 1u && step < 0x8000u)
      fw->stats.missed_samples += step - 1u;
  }
  fw->last_data_cntr = sample.data_cntr;
  fw->have_data_cntr = 1;
  if (sample.diag_stat != 0)
    ++fw->stats.diag_stat_errors;
  size = fw->imu.burst32 ? sins_wire_encode_imu32(frame, sizeof frame, &sample)
                         : sins_wire_encode_imu16(frame, sizeof frame, &sample);
  if (queue(fw, frame, size, &fw->stats.imu_frames))
    fw->stats.last_sample_t_us = sample.t_us;
}

static void serve_mag(sins_fw_t* fw) {
  sins_wire_mag_t sample;
  uint8_t frame[SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_MAG];
  if ((fw->flags & SINS_WIRE_INFO_FLAG_MAG_MISSING) || !fw->hal->mag_drdy(fw->hal->ctx))
    return;
  int32_t counts[3];
  sample.t_us = now_us(fw);
  rm3100_read_counts(&fw->mag, counts);
  mount_mag_axes(fw->config.mag_axes, counts, sample.counts);
  sample.cycle_count = fw->mag.cycle_count;
  if (queue(fw, frame, sins_wire_encode_mag(frame, sizeof frame, &sample), &fw->stats.mag_frames))
    fw->stats.last_sample_t_us = sample.t_us;
}

static void check_stall(sins_fw_t* fw) {
  if ((fw->flags & (SINS_WIRE_INFO_FLAG_IMU_MISSING | SINS_WIRE_INFO_FLAG_IMU_STALLED)) ||
      now_us(fw) - fw->last_drdy_us < SINS_FW_STALL_TIMEOUT_US)
    return;
  ++fw->stats.drdy_timeouts;
  set_flag(fw, SINS_WIRE_INFO_FLAG_IMU_STALLED, 1);
}

/* ---- Commands ---- */

static void send_ack(sins_fw_t* fw, const sins_wire_ack_t* ack) {
  uint8_t frame[SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_ACK];
  queue(fw, frame, sins_wire_encode_ack(frame, sizeof frame, ack), &fw->stats.ack_frames);
}

static int is_finite(float v) {
  uint32_t u;
  memcpy(&u, &v, 4);
  return (u & 0x7F800000u) != 0x7F800000u;
}

/* SET_RATES: status and detail (the field that was refused, or the register that failed). */
static void set_rates(sins_fw_t* fw, const uint8_t* payload, sins_wire_ack_t* ack) {
  sins_wire_set_rates_t r;
  float dec;
  uint8_t failed;
  sins_wire_parse_set_rates(payload, &r);
  ack->status = SINS_WIRE_STATUS_BAD_ARGUMENT;
  if (!is_finite(r.imu_rate_hz) || !(r.imu_rate_hz > 0.0f) ||
      !(r.imu_rate_hz <= (float)ADIS16470_INTERNAL_RATE_HZ)) {
    ack->detail = 1;
    return;
  }
  if (!is_finite(r.mag_rate_hz) || !(r.mag_rate_hz > 0.0f)) {
    ack->detail = 2;
    return;
  }
  if (sins_wire_rm3100_gain(r.mag_cycle_count) == 0.0f) {
    ack->detail = 3;
    return;
  }
  if (r.imu_wide32 > 1u) {
    ack->detail = 4;
    return;
  }
  dec = (float)ADIS16470_INTERNAL_RATE_HZ / r.imu_rate_hz - 1.0f + 0.5f; /* nearest */
  if (dec > 1999.0f)
    dec = 1999.0f;
  failed = apply_settings(fw, (uint16_t)dec, r.imu_wide32, r.mag_cycle_count,
                          rm3100_tmrc_for_rate(r.mag_rate_hz));
  ack->status = failed ? SINS_WIRE_STATUS_DEVICE_ERROR : SINS_WIRE_STATUS_OK;
  ack->detail = failed;
}

static void upload_calibration(sins_fw_t* fw, const uint8_t* payload, sins_wire_ack_t* ack) {
  sins_wire_calibration_t cal;
  int i;
  sins_wire_parse_calibration_body(payload, &cal);
  for (i = 0; i < 12; ++i) {
    const float v = i < 3 ? cal.hard_iron_uT[i] : cal.soft_iron[i - 3];
    if (!is_finite(v)) {
      ack->status = SINS_WIRE_STATUS_BAD_ARGUMENT;
      ack->detail = (uint16_t)(i + 1);
      return;
    }
  }
  if (!sins_fw_calibration_save(fw->hal, &cal)) {
    ack->status = SINS_WIRE_STATUS_STORAGE_ERROR;
    return;
  }
  fw->calibration = cal;
  fw->flags |= SINS_WIRE_INFO_FLAG_CALIBRATED;
}

static void handle_command(sins_fw_t* fw, uint8_t type, const uint8_t* payload) {
  sins_wire_ack_t ack;
  const int applies = type == SINS_WIRE_TYPE_SET_RATES || type == SINS_WIRE_TYPE_UPLOAD_CALIBRATION;
  ack.seq = sins_get_u16le(payload);
  ack.cmd_type = type;
  ack.status = SINS_WIRE_STATUS_OK;
  ack.detail = 0;
  ++fw->stats.commands;
  if (applies && fw->last_cmd_type == type && fw->last_cmd_seq == ack.seq) {
    send_ack(fw, &fw->last_ack); /* a retry: the first one was carried out already */
    return;
  }
  switch (type) {
    case SINS_WIRE_TYPE_REQUEST_INFO:
      send_ack(fw, &ack);
      send_info(fw, ack.seq);
      return;
    case SINS_WIRE_TYPE_READ_CALIBRATION: {
      uint8_t frame[SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_CALIBRATION];
      const uint16_t status =
          (fw->flags & SINS_WIRE_INFO_FLAG_CALIBRATED) ? SINS_WIRE_CAL_VALID : SINS_WIRE_CAL_NONE;
      send_ack(fw, &ack);
      queue(fw, frame,
            sins_wire_encode_calibration(frame, sizeof frame, ack.seq, status, &fw->calibration),
            &fw->stats.calibration_frames);
      return;
    }
    case SINS_WIRE_TYPE_SET_RATES:
      set_rates(fw, payload, &ack);
      break;
    case SINS_WIRE_TYPE_UPLOAD_CALIBRATION:
      upload_calibration(fw, payload, &ack);
      break;
    default:
      ack.status = SINS_WIRE_STATUS_UNSUPPORTED;
      break;
  }
  if (applies) {
    fw->last_cmd_type = type;
    fw->last_cmd_seq = ack.seq;
    fw->last_ack = ack;
  }
  send_ack(fw, &ack);
}

static void receive_commands(sins_fw_t* fw) {
  uint8_t bytes[64];
  size_t n, i;
  while ((n = fw->hal->uart_read(fw->hal->ctx, bytes, sizeof bytes)) > 0) {
    for (i = 0; i < n; ++i) {
      if (!sins_wire_rx_push(&fw->rx, bytes[i]))
        continue;
      do {
        const uint8_t type = sins_wire_rx_type(&fw->rx);
        /* Only host-to-device types (0x2_) are commands; anything else is not for us. */
        if ((type & 0xF0u) == 0x20u && sins_wire_rx_length(&fw->rx) >= 2u)
          handle_command(fw, type, sins_wire_rx_payload(&fw->rx));
      } while (sins_wire_rx_consume(&fw->rx));
    }
  }
  fw->stats.rx_crc_errors = fw->rx.crc_errors;
}

void sins_fw_poll(sins_fw_t* fw) {
  receive_commands(fw);
  serve_imu(fw);
  serve_mag(fw);
  check_stall(fw);
  if (now_us(fw) - fw->last_info_us >= SINS_FW_INFO_PERIOD_US)
    send_info(fw, 0);
  sins_fw_tx_ring_drain(&fw->tx, fw->hal);
}
