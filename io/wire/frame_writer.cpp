#include "io/wire/frame_writer.hpp"

namespace sins::wire {

std::size_t appendImuFrame(std::vector<std::uint8_t>& out, std::uint32_t t_us,
                           const adis16470::Burst& burst) {
  sins_wire_imu_t s{};
  s.t_us = t_us;
  s.diag_stat = burst.diag_stat;
  for (int i = 0; i < 3; ++i) {
    s.gyro[i] = burst.gyro[i];
    s.accel[i] = burst.accel[i];
  }
  s.temp_out = burst.temp_out;
  s.data_cntr = burst.data_cntr;
  return appendFrame(out, [&](std::uint8_t* buf, std::size_t cap) {
    return burst.wide32 ? sins_wire_encode_imu32(buf, cap, &s)
                        : sins_wire_encode_imu16(buf, cap, &s);
  });
}

std::size_t appendMagFrame(std::vector<std::uint8_t>& out, std::uint32_t t_us,
                           const rm3100::Counts& counts) {
  sins_wire_mag_t m{};
  m.t_us = t_us;
  m.counts[0] = counts.x;
  m.counts[1] = counts.y;
  m.counts[2] = counts.z;
  m.cycle_count = counts.cycle_count;
  return appendFrame(
      out, [&](std::uint8_t* buf, std::size_t cap) { return sins_wire_encode_mag(buf, cap, &m); });
}

}  // namespace sins::wire
