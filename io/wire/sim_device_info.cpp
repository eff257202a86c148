#include "io/wire/sim_device_info.hpp"

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"

namespace sins::wire {

sins_wire_device_info_t simDeviceInfo(const sim::DeviceConfig& device, std::uint8_t fw_major,
                                      std::uint8_t fw_minor, std::uint8_t fw_patch) {
  sins_wire_device_info_t info{};
  info.fw_major = fw_major;
  info.fw_minor = fw_minor;
  info.fw_patch = fw_patch;
  info.flags = device.burst32 ? SINS_WIRE_INFO_FLAG_IMU32 : 0u;
  info.imu_prod_id = kAdis16470ProdId;
  info.mag_revid = kRm3100RevId;
  info.device_serial = 0x51A51A00u;  // "SIM" board
  info.imu_rate_hz = static_cast<float>(device.imuRateHz());
  info.mag_rate_hz = static_cast<float>(device.mag.rate_hz);
  info.gyro_range_deg_s = static_cast<float>(device.gyro.range_deg_s);
  info.accel_range_g = static_cast<float>(device.accel.range_g);
  info.gyro_lsb_per_deg_s = static_cast<float>(
      device.burst32 ? adis16470::kGyroLsbPerDegPerSec32 : 1.0 / adis16470::kGyroDegPerSecPerLsb16);
  info.accel_lsb_per_g = static_cast<float>(device.burst32 ? adis16470::kAccelLsbPerG32
                                                           : 1.0 / adis16470::kAccelGPerLsb16);
  info.mag_lsb_per_uT =
      static_cast<float>(rm3100::gainLsbPerMicroTesla(device.mag.cycle_count).value_or(0.0));
  info.mag_cycle_count = device.mag.cycle_count;
  info.imu_dec_rate = device.dec_rate;
  return info;
}

}  // namespace sins::wire
