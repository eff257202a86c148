#pragma once
// The DEVICE_INFO a simulated device (sins-sim, the app's simulated source) reports for its
// configuration, so it describes itself exactly like real firmware would.
#include "core/sim/device_config.hpp"
#include "io/wire/sins_wire.h"

namespace sins::wire {

inline constexpr std::uint16_t kAdis16470ProdId = 0x4056;  ///< PROD_ID register value (16470)
inline constexpr std::uint8_t kRm3100RevId = 0x22;         ///< REVID register value

/// request_seq 0 (unsolicited); firmware version = the project version numbers given.
sins_wire_device_info_t simDeviceInfo(const sim::DeviceConfig& device, std::uint8_t fw_major,
                                      std::uint8_t fw_minor, std::uint8_t fw_patch);

}  // namespace sins::wire
