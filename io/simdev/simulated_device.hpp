#pragma once
// The device side of the wire protocol around the simulator: what the MCU firmware does.
// Produces the exact frames a real device sends (encoded with io/wire/sins_wire.h) and answers
// the host's commands: REQUEST_INFO -> DEVICE_INFO, SET_RATES -> ACK/NAK (and new rates),
// UPLOAD_CALIBRATION -> ACK (stored), READ_CALIBRATION -> CALIBRATION.
#include <QByteArray>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/sim/simulator.hpp"
#include "io/wire/binary_decoder.hpp"
#include "io/wire/sins_wire.h"

namespace sins::io {

struct SimulatedDeviceSettings {
  sim::ScenarioConfig scenario = sim::scenarioDefaults("static");
  sim::DeviceConfig device;
  std::uint64_t seed = 1;
  bool loop = true;  ///< at the scenario's end, start it again (the clock keeps running)
  std::uint32_t device_serial = 0x51E50001u;
};

class SimulatedDevice {
 public:
  explicit SimulatedDevice(SimulatedDeviceSettings settings);
  ~SimulatedDevice();

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  /// Appends the frames of every sample up to device time `t_s` (seconds since power-on).
  /// False once the scenario ended (never with loop) or on a configuration error.
  bool produceUntil(double t_s, QByteArray& out);
  /// Bytes from the host (any chunking); the replies are appended to `out`.
  void receiveFromHost(const QByteArray& bytes, QByteArray& out);

  /// DEVICE_INFO as sent now (request_seq 0 = unsolicited, as at boot).
  sins_wire_device_info_t deviceInfo(std::uint16_t request_seq = 0) const;
  QByteArray deviceInfoFrame(std::uint16_t request_seq = 0) const;
  const std::optional<sins_wire_calibration_t>& storedCalibration() const { return calibration_; }
  const sim::DeviceConfig& deviceConfig() const { return settings_.device; }
  /// Device time of the last produced sample, s.
  double timeS() const { return last_time_s_; }
  std::uint64_t imuFramesSent() const { return imu_frames_; }
  std::uint64_t magFramesSent() const { return mag_frames_; }
  std::uint64_t commandsReceived() const { return commands_; }

 private:
  bool startSimulator(double offset_s);
  void handle(const wire::CommandEvent& cmd, QByteArray& out);
  void ack(std::uint16_t seq, std::uint8_t type, std::uint8_t status, QByteArray& out);
  void encode(const sim::Event& e, QByteArray& out);

  SimulatedDeviceSettings settings_;
  std::uint32_t clock_origin_us_ = 0;  ///< MCU clock at power-on
  std::unique_ptr<sim::Simulator> sim_;
  double offset_s_ = 0.0;  ///< device time at the current simulator's t = 0
  sim::Event pending_;
  bool has_pending_ = false;
  bool ended_ = false;
  double last_time_s_ = 0.0;
  std::uint16_t last_data_cntr_ = 0;
  std::optional<sins_wire_calibration_t> calibration_;
  wire::BinaryDecoder host_decoder_;
  std::string error_;
  std::uint64_t imu_frames_ = 0, mag_frames_ = 0, commands_ = 0;
};

}  // namespace sins::io
