#pragma once
#include <cstddef>
#include <cstdint>

namespace sins::wire {
/// CRC-32 (IEEE), identical to sins_crc32_update() of sins_crc.h; pass 0 to start.
std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t len);
inline std::uint32_t crc32(const std::uint8_t* data, std::size_t len) {
  return crc32Update(0u, data, len);
}
}  // namespace sins::wire
