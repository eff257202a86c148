#pragma once
// C++ convenience over the C encoders of sins_wire.h: device-unit samples (core/device types) to
// frames appended to a byte vector. Used by the simulator's wire output and the simulated device.
#include <cstdint>
#include <vector>

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"
#include "io/wire/sins_wire.h"

namespace sins::wire {

/// IMU16 or IMU32 frame (by burst.wide32) appended to `out`; returns the frame size.
std::size_t appendImuFrame(std::vector<std::uint8_t>& out, std::uint32_t t_us,
                           const adis16470::Burst& burst);
/// MAG frame appended to `out`; returns the frame size.
std::size_t appendMagFrame(std::vector<std::uint8_t>& out, std::uint32_t t_us,
                           const rm3100::Counts& counts);
/// Any frame encoded by `encode(buf, cap)` (one of the sins_wire_encode_* calls) appended.
template <class Encode>
std::size_t appendFrame(std::vector<std::uint8_t>& out, Encode&& encode) {
  const std::size_t at = out.size();
  out.resize(at + SINS_WIRE_MAX_FRAME);
  const std::size_t n = encode(out.data() + at, std::size_t{SINS_WIRE_MAX_FRAME});
  out.resize(at + n);
  return n;
}

}  // namespace sins::wire
