#pragma once
// Helpers for the fault-injection tests: the io tests' event-loop helpers and pseudo-terminal
// (the test drives it as the device), and wire frames of known samples.
#include <QByteArray>

#include <cstdint>
#include <vector>

#include "io/io_test_support.hpp"
#include "io/pty_pair.hpp"
#include "io/wire/frame_writer.hpp"

namespace sins::reliability {

// The event-loop helpers are the io tests' own (one QCoreApplication per process either way).
using io::test::coreApp;
using io::test::Pty;
using io::test::spinFor;
using io::test::spinUntil;

/// IMU16 frames with consecutive DATA_CNTR values starting at `first` (one every 500 us), and a
/// MAG frame every fourth sample: what a 2 kHz device sends.
inline QByteArray deviceFrames(int first, int n) {
  std::vector<std::uint8_t> bytes;
  for (int i = first; i < first + n; ++i) {
    adis16470::Burst b;
    b.gyro = {i % 100, -20, 30};
    b.accel = {0, 0, 800};
    b.data_cntr = static_cast<std::uint16_t>(i);
    wire::appendImuFrame(bytes, 500u * static_cast<std::uint32_t>(i), b);
    if (i % 4 == 0)
      wire::appendMagFrame(bytes, 500u * static_cast<std::uint32_t>(i) + 100u,
                           rm3100::Counts{2000, -300, -4000, 200});
  }
  return QByteArray(reinterpret_cast<const char*>(bytes.data()),
                    static_cast<qsizetype>(bytes.size()));
}

}  // namespace sins::reliability
