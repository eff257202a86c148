#pragma once
// What every stream decoder (binary frames, Raw: text, CSV text) produces: one event per decoded
// frame or line, samples already in SI units, plus the counters the UI shows.
#include <array>
#include <cstdint>
#include <variant>

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"
#include "core/types/samples.hpp"
#include "io/wire/sins_wire.h"

namespace sins::wire {

/// An IMU sample in SI units plus, for binary frames, the raw burst it came from.
struct ImuEvent {
  ImuSample sample;               ///< SI; t_s from the unwrapped MCU time stamp
  adis16470::Burst burst;         ///< device units (valid when has_burst)
  std::uint32_t t_us = 0;         ///< MCU time stamp as sent (0 for text formats)
  bool has_burst = true;          ///< false for text formats (no raw burst there)
  std::uint16_t lost_before = 0;  ///< samples missing before this one (from DATA_CNTR)
  bool duplicate = false;         ///< same DATA_CNTR as the previous sample
};

/// A magnetometer sample in SI units plus, for binary frames, the raw counts.
struct MagEvent {
  MagSample sample;        ///< SI (µT)
  rm3100::Counts counts;   ///< device units (valid when has_counts)
  std::uint32_t t_us = 0;  ///< MCU time stamp as sent (0 for text formats)
  bool has_counts = true;  ///< false for text formats
};

struct DeviceInfoEvent {
  sins_wire_device_info_t info{};
};

/// CALIBRATION reply (device to host).
struct CalibrationEvent {
  std::uint16_t request_seq = 0;
  std::uint16_t status = SINS_WIRE_CAL_VALID;  ///< SINS_WIRE_CAL_*
  sins_wire_calibration_t calibration{};
};

/// ACK / NAK (device to host); ack.status == SINS_WIRE_STATUS_OK is an ACK.
struct AckEvent {
  sins_wire_ack_t ack{};
};

/// A host-to-device command, as the (simulated) device sees it.
struct CommandEvent {
  std::uint8_t type = 0;  ///< SINS_WIRE_TYPE_REQUEST_INFO, _SET_RATES, ...
  std::uint16_t seq = 0;
  sins_wire_set_rates_t set_rates{};      ///< valid for SET_RATES
  sins_wire_calibration_t calibration{};  ///< valid for UPLOAD_CALIBRATION
};

using Event =
    std::variant<ImuEvent, MagEvent, DeviceInfoEvent, CalibrationEvent, AckEvent, CommandEvent>;

/// Counters of one decoder since construction or reset(). Every byte fed ends up either in an
/// accepted frame / line, in garbage_bytes, or still pending in the decoder.
struct DecoderCounters {
  std::uint64_t bytes = 0;        ///< bytes fed
  std::uint64_t frames = 0;       ///< frames (binary) or sample lines (text) accepted
  std::uint64_t frame_bytes = 0;  ///< bytes of the accepted frames / lines
  std::array<std::uint64_t, 256> frames_by_type{};  ///< accepted binary frames per type byte
  std::uint64_t imu_samples = 0;                    ///< IMU events emitted
  std::uint64_t mag_samples = 0;                    ///< magnetometer events emitted
  std::uint64_t crc_errors = 0;                     ///< candidate frames whose CRC did not match
  std::uint64_t bad_lengths = 0;        ///< candidate frames with an impossible length field
  std::uint64_t bad_versions = 0;       ///< sync found but protocol version is not 1
  std::uint64_t unknown_types = 0;      ///< valid frames of a type this decoder does not know
  std::uint64_t resyncs = 0;            ///< times the decoder lost lock and had to search
  std::uint64_t garbage_bytes = 0;      ///< bytes discarded while searching
  std::uint64_t lost_samples = 0;       ///< IMU samples missing according to DATA_CNTR
  std::uint64_t duplicate_samples = 0;  ///< IMU samples repeating the previous DATA_CNTR
  std::uint64_t counter_jumps = 0;      ///< DATA_CNTR went backwards (device reset?)
  std::uint64_t bad_cycle_counts = 0;   ///< MAG frames with a cycle count of unknown gain (dropped)
  std::uint64_t lines = 0;              ///< text: complete lines seen (empty lines excluded)
  std::uint64_t bad_lines = 0;          ///< text: lines that looked like samples but did not parse
  std::uint64_t ignored_lines = 0;      ///< text: other lines (comments, Uni:, Cal1: ...)
  std::uint64_t overlong_lines = 0;     ///< text: lines longer than the limit (discarded)
};

}  // namespace sins::wire
