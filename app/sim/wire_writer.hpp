#pragma once
// sins-sim --format wire: binary frames of the SINS wire protocol (io/wire/sins_wire.h,
// docs/protocol.md): a DEVICE_INFO first and once per simulated second, then IMU16/IMU32 and
// MAG frames in time order. The default format for --pty.
#include <memory>

#include "app/sim/output_writer.hpp"

namespace sins::simapp {

std::unique_ptr<OutputWriter> makeWireWriter(ByteSink& sink);

}  // namespace sins::simapp
