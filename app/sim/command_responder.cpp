#include "app/sim/command_responder.hpp"

namespace sins::simapp {
namespace {

std::string frame(const std::uint8_t* buf, std::size_t n) {
  return std::string(reinterpret_cast<const char*>(buf), n);
}

std::string ack(std::uint16_t seq, std::uint8_t type, std::uint8_t status) {
  sins_wire_ack_t a{};
  a.seq = seq;
  a.cmd_type = type;
  a.status = status;
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  return frame(buf, sins_wire_encode_ack(buf, sizeof buf, &a));
}

}  // namespace

CommandResponder::CommandResponder() {
  sins_wire_rx_init(&rx_);
}

std::string CommandResponder::onBytes(const std::uint8_t* data, std::size_t size) {
  std::string out;
  for (std::size_t i = 0; i < size; ++i) {
    if (sins_wire_rx_push(&rx_, data[i])) {
      out += handle(sins_wire_rx_type(&rx_), sins_wire_rx_payload(&rx_));
      sins_wire_rx_consume(&rx_);
    }
  }
  return out;
}

std::string CommandResponder::handle(std::uint8_t type, const std::uint8_t* payload) {
  ++commands_;
  const std::uint16_t seq = sins_get_u16le(payload);
  switch (type) {
    case SINS_WIRE_TYPE_UPLOAD_CALIBRATION: {
      sins_wire_calibration_t c{};
      sins_wire_parse_calibration_body(payload, &c);
      calibration_ = c;
      return ack(seq, type, SINS_WIRE_STATUS_OK);
    }
    case SINS_WIRE_TYPE_READ_CALIBRATION: {
      sins_wire_calibration_t c{};
      c.soft_iron[0] = c.soft_iron[4] = c.soft_iron[8] = 1.0f;
      if (calibration_) {
        c = *calibration_;
      }
      std::uint8_t buf[SINS_WIRE_MAX_FRAME];
      return ack(seq, type, SINS_WIRE_STATUS_OK) +
             frame(buf, sins_wire_encode_calibration(
                            buf, sizeof buf, seq,
                            calibration_ ? SINS_WIRE_CAL_VALID : SINS_WIRE_CAL_NONE, &c));
    }
    default:
      return ack(seq, type, SINS_WIRE_STATUS_UNSUPPORTED);
  }
}

}  // namespace sins::simapp
