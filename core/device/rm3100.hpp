#pragma once
// PNI RM3100 magnetometer: 24-bit two's-complement measurement results and the gain that the
// cycle count sets (datasheet table 'Cycle count, gain, sample rate').
#include <cstdint>
#include <optional>

namespace sins::rm3100 {

inline constexpr std::uint16_t kDefaultCycleCount = 200;
inline constexpr std::int32_t kCountMax = (1 << 23) - 1;  ///< 24-bit two's complement
inline constexpr std::int32_t kCountMin = -(1 << 23);

/// Gain in LSB per µT for the datasheet's cycle counts (50, 100, 200, 300, 400); nullopt otherwise.
inline std::optional<double> gainLsbPerMicroTesla(std::uint16_t cycle_count) {
  switch (cycle_count) {
    case 50:
      return 20.0;
    case 100:
      return 38.0;
    case 200:
      return 75.0;
    case 300:
      return 113.0;
    case 400:
      return 150.0;
    default:
      return std::nullopt;
  }
}

/// Sign-extends a 24-bit two's-complement value held in the low bytes of `raw`.
inline std::int32_t signExtend24(std::uint32_t raw) {
  raw &= 0x00FFFFFFu;
  return (raw & 0x00800000u) ? static_cast<std::int32_t>(raw | 0xFF000000u)
                             : static_cast<std::int32_t>(raw);
}

/// One measurement: X/Y/Z counts and the cycle count they were taken with.
struct Counts {
  std::int32_t x = 0, y = 0, z = 0;
  std::uint16_t cycle_count = kDefaultCycleCount;
};

}  // namespace sins::rm3100
