#pragma once
// The device side of the command link for `sins-sim --pty`: reads host frames
// (sins_wire_rx.h, as the firmware does) and answers UPLOAD_CALIBRATION (stored, ACK) and
// READ_CALIBRATION (CALIBRATION reply); any other command gets ACK "unsupported".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "io/wire/sins_wire_rx.h"

namespace sins::simapp {

class CommandResponder {
 public:
  CommandResponder();
  /// Feeds bytes from the host; returns the reply frames (empty if none).
  std::string onBytes(const std::uint8_t* data, std::size_t size);
  std::uint64_t commands() const { return commands_; }

 private:
  std::string handle(std::uint8_t type, const std::uint8_t* payload);

  sins_wire_rx_t rx_{};
  std::optional<sins_wire_calibration_t> calibration_;
  std::uint64_t commands_ = 0;
};

}  // namespace sins::simapp
