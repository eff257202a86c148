#pragma once
// Helpers for the fault-injection tests: the io tests' event-loop helpers, a pseudo-terminal the
// test drives as the device, and wire frames of known samples.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <functional>
#include <vector>

#include "io/io_test_support.hpp"
#include "io/wire/frame_writer.hpp"

namespace sins::reliability {

// The event-loop helpers are the io tests' own (one QCoreApplication per process either way).
using io::test::coreApp;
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

/// A pty whose master the test holds (the device side); the source opens the slave by path.
struct Pty {
  int master = -1;
  QString slave_path;
  bool open() {
    int slave = -1;
    char name[256] = {};
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0)
      return false;
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    tcsetattr(slave, TCSANOW, &t);
    ::close(slave);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    slave_path = QString::fromLocal8Bit(name);
    return true;
  }
  /// Writes everything, running the event loop while the pty buffer is full. False on error.
  bool write(const QByteArray& b) const {
    qsizetype done = 0;
    QElapsedTimer t;
    t.start();
    while (done < b.size() && t.elapsed() < 3000) {
      const ssize_t n = ::write(master, b.constData() + done, static_cast<size_t>(b.size() - done));
      if (n > 0)
        done += n;
      else if (n < 0 && errno != EAGAIN)
        return false;
      else
        spinFor(1);
    }
    return done == b.size();
  }
  void close() {
    if (master >= 0)
      ::close(master);
    master = -1;
  }
  ~Pty() { close(); }
};

}  // namespace sins::reliability
