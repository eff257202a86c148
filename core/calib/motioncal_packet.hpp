#pragma once
// MotionCal's binary calibration packet, as boards running PJRC's / Adafruit's sensor
// calibration code (Adafruit_Sensor_Calibration) receive it: 68 bytes.
//
//   0..1    signature 117, 84
//   2..65   16 little-endian IEEE-754 floats:
//           [0..2] accelerometer zero-g offsets, [3..5] gyro zero-rate offsets (both sent as 0:
//           this is a magnetometer calibration), [6..8] hard iron (uT), [9] field (uT),
//           [10..12] soft iron W00 W11 W22, [13] W01, [14] W02, [15] W12 (W is symmetric)
//   66..67  CRC-16 of bytes 0..65 (reflected polynomial 0xA001, initial 0xFFFF), low byte first;
//           the CRC of all 68 bytes is then 0
//
// The receiver applies m_cal = W (m_raw - b) in the magnetometer's axes, as MagCalibration does
// before its axis map; MotionCal's older 52-byte form (no accel/gyro/field) is not produced.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "core/calib/mag_calibration.hpp"

namespace sins::calib {

inline constexpr std::size_t kMotionCalPacketSize = 68;
using MotionCalPacket = std::array<std::uint8_t, kMotionCalPacketSize>;

/// CRC-16 (0xA001 reflected, as avr-libc's _crc16_update) of bytes, starting from crc.
std::uint16_t motionCalCrc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

/// The packet for a calibration (floats rounded to nearest; the axis map is not part of it).
MotionCalPacket motionCalPacket(const MagCalibration& calibration);

/// The calibration a packet carries; nullopt for a wrong size, signature or CRC.
std::optional<MagCalibration> parseMotionCalPacket(std::span<const std::uint8_t> bytes);

}  // namespace sins::calib
