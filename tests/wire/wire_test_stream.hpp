#pragma once
// Test helper: a random but reproducible stream of every frame type, with the expected bursts.
#include <cstdint>
#include <random>
#include <vector>

#include "io/wire/sins_wire.h"

namespace sins::wire::test {

struct Frame {
  std::uint8_t type = 0;
  std::vector<std::uint8_t> bytes;
  sins_wire_imu_t imu{};
  sins_wire_mag_t mag{};
};

inline std::vector<std::uint8_t> encodeWith(std::size_t (*enc)(std::uint8_t*, std::size_t,
                                                               const sins_wire_imu_t*),
                                            const sins_wire_imu_t& s) {
  std::vector<std::uint8_t> b(SINS_WIRE_MAX_FRAME);
  b.resize(enc(b.data(), b.size(), &s));
  return b;
}

/// `count` frames: mostly IMU (16-bit or 32-bit as `wide32`), a MAG every 4th, and every other
/// type now and then. Time stamps start near the uint32 wrap so unwrapping is exercised.
inline std::vector<Frame> makeFrames(std::size_t count, bool wide32, std::uint32_t seed,
                                     bool other_types = true) {
  std::mt19937 rng(seed);
  std::vector<Frame> frames;
  frames.reserve(count);
  std::uint32_t t_us = 0xFFFFFFFFu - 20000u;
  std::uint16_t cntr = 65500;
  std::uniform_int_distribution<int> w16(-32768, 32767);
  std::uniform_int_distribution<std::int32_t> w32(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<std::int32_t> m24(-(1 << 23), (1 << 23) - 1);
  for (std::size_t k = 0; k < count; ++k) {
    Frame f;
    std::vector<std::uint8_t> b(SINS_WIRE_MAX_FRAME);
    std::size_t n = 0;
    const std::size_t slot = k % 16;
    if (slot % 4 == 3) {
      f.type = SINS_WIRE_TYPE_MAG;
      f.mag.t_us = t_us + 137u;
      for (auto& c : f.mag.counts)
        c = m24(rng);
      static const std::uint16_t kCycles[] = {50, 100, 200, 300, 400};
      f.mag.cycle_count = kCycles[rng() % 5];
      n = sins_wire_encode_mag(b.data(), b.size(), &f.mag);
    } else if (other_types && slot == 14) {
      const std::uint16_t seq = static_cast<std::uint16_t>(k);
      switch ((k / 16) % 7) {
        case 0: {
          sins_wire_device_info_t info{};
          info.request_seq = seq;
          info.fw_major = 1;
          info.imu_prod_id = 0x4056;
          info.imu_rate_hz = 2000.0f;
          info.mag_cycle_count = 200;
          n = sins_wire_encode_device_info(b.data(), b.size(), &info);
          f.type = SINS_WIRE_TYPE_DEVICE_INFO;
          break;
        }
        case 1: {
          sins_wire_calibration_t cal{};
          cal.hard_iron_uT[0] = 12.5f;
          cal.soft_iron[0] = cal.soft_iron[4] = cal.soft_iron[8] = 1.0f;
          n = sins_wire_encode_calibration(b.data(), b.size(), seq, SINS_WIRE_CAL_VALID, &cal);
          f.type = SINS_WIRE_TYPE_CALIBRATION;
          break;
        }
        case 2: {
          sins_wire_ack_t ack{seq, SINS_WIRE_TYPE_SET_RATES, SINS_WIRE_STATUS_OK, 0};
          n = sins_wire_encode_ack(b.data(), b.size(), &ack);
          f.type = SINS_WIRE_TYPE_ACK;
          break;
        }
        case 3:
          n = sins_wire_encode_request_info(b.data(), b.size(), seq);
          f.type = SINS_WIRE_TYPE_REQUEST_INFO;
          break;
        case 4: {
          sins_wire_set_rates_t r{seq, 200.0f, 100.0f, 200, 1, 0};
          n = sins_wire_encode_set_rates(b.data(), b.size(), &r);
          f.type = SINS_WIRE_TYPE_SET_RATES;
          break;
        }
        case 5: {
          sins_wire_calibration_t cal{};
          cal.soft_iron[1] = -0.25f;
          n = sins_wire_encode_upload_calibration(b.data(), b.size(), seq, &cal);
          f.type = SINS_WIRE_TYPE_UPLOAD_CALIBRATION;
          break;
        }
        default:
          n = sins_wire_encode_read_calibration(b.data(), b.size(), seq);
          f.type = SINS_WIRE_TYPE_READ_CALIBRATION;
          break;
      }
    } else {
      f.type = wide32 ? SINS_WIRE_TYPE_IMU32 : SINS_WIRE_TYPE_IMU16;
      t_us += 500u;
      f.imu.t_us = t_us;
      f.imu.diag_stat = static_cast<std::uint16_t>(rng() & 0xFEu);
      for (int i = 0; i < 3; ++i) {
        f.imu.gyro[i] = wide32 ? w32(rng) : w16(rng);
        f.imu.accel[i] = wide32 ? w32(rng) : w16(rng);
      }
      f.imu.temp_out = static_cast<std::int16_t>(w16(rng));
      f.imu.data_cntr = cntr++;
      n = wide32 ? sins_wire_encode_imu32(b.data(), b.size(), &f.imu)
                 : sins_wire_encode_imu16(b.data(), b.size(), &f.imu);
    }
    b.resize(n);
    f.bytes = std::move(b);
    frames.push_back(std::move(f));
  }
  return frames;
}

inline std::vector<std::uint8_t> concat(const std::vector<Frame>& frames) {
  std::vector<std::uint8_t> out;
  for (const auto& f : frames)
    out.insert(out.end(), f.bytes.begin(), f.bytes.end());
  return out;
}

}  // namespace sins::wire::test
