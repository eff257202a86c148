#include "core/calib/motioncal_packet.hpp"

#include <cstring>

namespace sins::calib {
namespace {

constexpr std::uint8_t kSignature0 = 117;
constexpr std::uint8_t kSignature1 = 84;
constexpr std::size_t kFloatCount = 16;

// Index of W(r, c) among the 16 floats.
constexpr int kSoftIronSlot[3][3] = {{10, 13, 14}, {13, 11, 15}, {14, 15, 12}};

}  // namespace

std::uint16_t motionCalCrc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ b);
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 1u) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001u)
                       : static_cast<std::uint16_t>(crc >> 1);
    }
  }
  return crc;
}

MotionCalPacket motionCalPacket(const MagCalibration& cal) {
  float values[kFloatCount] = {};
  for (int i = 0; i < 3; ++i) {
    values[6 + i] = static_cast<float>(cal.hard_iron_uT(i));
    for (int j = i; j < 3; ++j) {
      values[kSoftIronSlot[i][j]] = static_cast<float>(cal.soft_iron_W(i, j));
    }
  }
  values[9] = static_cast<float>(cal.field_uT);
  MotionCalPacket p{};
  p[0] = kSignature0;
  p[1] = kSignature1;
  for (std::size_t k = 0; k < kFloatCount; ++k) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &values[k], sizeof bits);
    for (std::size_t byte = 0; byte < 4; ++byte) {
      p[2 + 4 * k + byte] = static_cast<std::uint8_t>(bits >> (8 * byte));
    }
  }
  const std::uint16_t crc = motionCalCrc16(std::span(p).first(kMotionCalPacketSize - 2));
  p[66] = static_cast<std::uint8_t>(crc & 0xFFu);
  p[67] = static_cast<std::uint8_t>(crc >> 8);
  return p;
}

std::optional<MagCalibration> parseMotionCalPacket(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kMotionCalPacketSize || bytes[0] != kSignature0 || bytes[1] != kSignature1 ||
      motionCalCrc16(bytes) != 0) {
    return std::nullopt;
  }
  float values[kFloatCount];
  for (std::size_t k = 0; k < kFloatCount; ++k) {
    std::uint32_t bits = 0;
    for (std::size_t byte = 0; byte < 4; ++byte) {
      bits |= static_cast<std::uint32_t>(bytes[2 + 4 * k + byte]) << (8 * byte);
    }
    std::memcpy(&values[k], &bits, sizeof bits);
  }
  MagCalibration cal;
  for (int i = 0; i < 3; ++i) {
    cal.hard_iron_uT(i) = values[6 + i];
    for (int j = 0; j < 3; ++j) {
      cal.soft_iron_W(i, j) = values[kSoftIronSlot[i][j]];
    }
  }
  cal.field_uT = values[9];
  return cal;
}

}  // namespace sins::calib
