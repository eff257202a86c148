#pragma once
// Sensor samples in SI units, as every estimator consumes them.
// Device units exist only at the io boundary; see io/ for the conversions.
#include <Eigen/Core>
#include <cstdint>

namespace sins {

inline constexpr double kStandardGravity_m_s2 = 9.80665;  // CGPM 1901, m/s^2
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

/// One IMU sample (ADIS16470 gyro + accelerometer) in the body frame.
struct ImuSample {
  double t_s = 0.0;                                           ///< host time base, seconds
  Eigen::Vector3d gyro_body_rad_s = Eigen::Vector3d::Zero();  ///< angular rate, rad/s
  Eigen::Vector3d acc_body_m_s2 = Eigen::Vector3d::Zero();    ///< specific force, m/s^2
  double temperature_c = 0.0;      ///< IMU temperature, degC (NaN if unknown)
  std::uint16_t data_counter = 0;  ///< ADIS16470 DATA_CNTR
};

/// One magnetometer sample (RM3100) in the magnetometer's sensor frame.
struct MagSample {
  double t_s = 0.0;                                         ///< host time base, seconds
  Eigen::Vector3d mag_sensor_uT = Eigen::Vector3d::Zero();  ///< flux density, microtesla
};

}  // namespace sins
