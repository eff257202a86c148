#include "motion_feed.h"

#include "sins_wire.h"

void motion_feed_init(motion_feed_t* feed, const uint8_t* data, uint32_t max_bytes) {
  memset(feed, 0, sizeof *feed);
  feed->next = data;
  feed->end = data + max_bytes;
  feed->accel32[2] = (int32_t)SINS_WIRE_IMU32_ACCEL_LSB_PER_G;
}

/* Length of a valid frame at p, 0 at the end of the stream (the loaded RAM after it is zero). */
static size_t frame_at(const motion_feed_t* feed, const uint8_t* p) {
  size_t len;
  if (feed->end - p < (ptrdiff_t)SINS_WIRE_OVERHEAD || p[0] != SINS_WIRE_SYNC0 ||
      p[1] != SINS_WIRE_SYNC1)
    return 0;
  len = sins_get_u16le(p + 4);
  if ((size_t)(feed->end - p) < SINS_WIRE_OVERHEAD + len)
    return 0;
  return SINS_WIRE_OVERHEAD + len;
}

/* Consumes frames up to and including the IMU frame number `index`. */
static void advance_to(motion_feed_t* feed, uint32_t index) {
  size_t size;
  while (feed->imu_index <= index && (size = frame_at(feed, feed->next)) > 0) {
    const uint8_t* payload = feed->next + SINS_WIRE_HEADER_SIZE;
    const uint8_t type = feed->next[3];
    feed->next += size;
    if (type == SINS_WIRE_TYPE_IMU32 || type == SINS_WIRE_TYPE_IMU16) {
      sins_wire_imu_t s;
      int i;
      if (type == SINS_WIRE_TYPE_IMU32)
        sins_wire_parse_imu32(payload, &s);
      else
        sins_wire_parse_imu16(payload, &s);
      for (i = 0; i < 3; ++i) {
        const uint32_t shift = type == SINS_WIRE_TYPE_IMU16 ? 16u : 0u;
        feed->gyro32[i] = (int32_t)((uint32_t)s.gyro[i] << shift);
        feed->accel32[i] = (int32_t)((uint32_t)s.accel[i] << shift);
      }
      feed->temp_out = s.temp_out;
      feed->imu_t_us = s.t_us;
      if (!feed->have_first) {
        feed->first_t_us = s.t_us;
        feed->have_first = 1;
      }
      ++feed->imu_index;
    } else if (type == SINS_WIRE_TYPE_MAG) {
      sins_wire_mag_t m;
      float gain;
      int i;
      sins_wire_parse_mag(payload, &m);
      gain = sins_wire_rm3100_gain(m.cycle_count);
      for (i = 0; i < 3 && gain > 0.0f; ++i)
        feed->field_uT[i] = (float)m.counts[i] / gain;
    }
  }
}

static void imu_at(void* ctx, uint32_t t_us, int32_t gyro32[3], int32_t accel32[3],
                   int16_t* temp_out) {
  motion_feed_t* feed = (motion_feed_t*)ctx;
  int i;
  advance_to(feed, t_us / SENSOR_BOARD_TICK_US);
  for (i = 0; i < 3; ++i) {
    gyro32[i] = feed->gyro32[i];
    accel32[i] = feed->accel32[i];
  }
  *temp_out = feed->temp_out;
}

static void field_at(void* ctx, uint32_t t_us, float field_uT[3]) {
  const motion_feed_t* feed = (const motion_feed_t*)ctx;
  int i;
  (void)t_us; /* imu_at has already moved the stream to this time */
  for (i = 0; i < 3; ++i)
    field_uT[i] = feed->field_uT[i];
}

sensor_feed_t motion_feed_callbacks(motion_feed_t* feed) {
  sensor_feed_t f;
  f.ctx = feed;
  f.imu = imu_at;
  f.field = field_at;
  return f;
}
