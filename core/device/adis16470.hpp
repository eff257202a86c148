#pragma once
// Analog Devices ADIS16470 IMU: register-level data as the MCU reads it in burst mode, and the
// datasheet scale factors that turn it into SI units. Used by the simulator (to quantise) and by
// the io decoders (to convert); nothing else should see device units.
#include <array>
#include <cstdint>

#include "core/types/samples.hpp"

namespace sins::adis16470 {

inline constexpr double kInternalSampleRate_Hz = 2000.0;  ///< ODR = 2000 SPS / (DEC_RATE + 1)

// 16-bit burst words (X_GYRO_OUT, X_ACCL_OUT, ...).
inline constexpr double kGyroDegPerSecPerLsb16 = 0.1;  ///< °/s per LSB
inline constexpr double kAccelGPerLsb16 = 1.25e-3;     ///< g per LSB (1.25 mg)
// 32-bit words (X_GYRO_OUT << 16 | X_GYRO_LOW).
inline constexpr double kGyroLsbPerDegPerSec32 = 655360.0;  ///< LSB per °/s
inline constexpr double kAccelLsbPerG32 = 52428800.0;       ///< LSB per g
inline constexpr double kTempDegCPerLsb = 0.1;              ///< TEMP_OUT, °C per LSB (25 °C = 0)
inline constexpr double kGyroRange_deg_s = 2000.0;          ///< ADIS16470: ±2000 °/s
inline constexpr double kAccelRange_g = 40.0;               ///< ±40 g

/// DIAG_STAT bits (datasheet table 'DIAG_STAT bit assignments').
enum DiagStat : std::uint16_t {
  kDiagDataPathOverrun = 1u << 1,
  kDiagFlashUpdateFailure = 1u << 2,
  kDiagSpiCommunicationError = 1u << 3,
  kDiagStandbyMode = 1u << 4,
  kDiagSensorFailure = 1u << 5,
  kDiagMemoryFailure = 1u << 6,
  kDiagClockError = 1u << 7,
};

/// One burst read. In 16-bit mode gyro/accel hold sign-extended 16-bit words; in 32-bit mode the
/// full 32-bit (OUT << 16 | LOW) values.
struct Burst {
  std::uint16_t diag_stat = 0;
  std::array<std::int32_t, 3> gyro{};
  std::array<std::int32_t, 3> accel{};
  std::int16_t temp_out = 0;
  std::uint16_t data_cntr = 0;
  bool wide32 = false;
};

inline double gyroLsbPerRadPerSec(bool wide32) {
  return (wide32 ? kGyroLsbPerDegPerSec32 : 1.0 / kGyroDegPerSecPerLsb16) / kDegToRad;
}
inline double accelLsbPerMs2(bool wide32) {
  return (wide32 ? kAccelLsbPerG32 : 1.0 / kAccelGPerLsb16) / kStandardGravity_m_s2;
}

/// Burst in device units to an SI sample at host time t_s.
inline ImuSample toSi(const Burst& b, double t_s) {
  ImuSample s;
  s.t_s = t_s;
  const double g = 1.0 / gyroLsbPerRadPerSec(b.wide32);
  const double a = 1.0 / accelLsbPerMs2(b.wide32);
  for (int i = 0; i < 3; ++i) {
    s.gyro_body_rad_s[i] = b.gyro[i] * g;
    s.acc_body_m_s2[i] = b.accel[i] * a;
  }
  s.temperature_c = 25.0 + b.temp_out * kTempDegCPerLsb;
  s.data_counter = b.data_cntr;
  return s;
}

}  // namespace sins::adis16470
