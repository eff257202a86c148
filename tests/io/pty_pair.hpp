#pragma once
// A pseudo-terminal pair for serial tests: the test holds the master and plays the device; the
// code under test opens the slave by path, as it opens a USB serial adapter. Used by the io tests
// and the reliability fault tests.
#include <QByteArray>
#include <QElapsedTimer>
#include <QString>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "io_test_support.hpp"

namespace sins::io::test {

/// A pty whose master the test holds; the slave fd is closed right away (the source opens it
/// by path).
struct Pty {
  int master = -1;
  QString slave_path;
  bool open() {
    int slave = -1;
    char name[256] = {};
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0)
      return false;
    // Raw on both sides, so bytes pass unchanged even before QSerialPort configures the slave.
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    tcsetattr(slave, TCSANOW, &t);
    ::close(slave);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    slave_path = QString::fromLocal8Bit(name);
    return true;
  }
  /// Writes everything; while the pty buffer is full the event loop runs (the reader is in this
  /// thread). False on a write error or after 3 s (sanitizer builds are slow readers).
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
  /// What the code under test sent to the device so far (non-blocking).
  QByteArray readAvailable() const {
    QByteArray out;
    char buf[512];
    ssize_t n;
    while ((n = ::read(master, buf, sizeof buf)) > 0)
      out.append(buf, n);
    return out;
  }
  void close() {
    if (master >= 0)
      ::close(master);
    master = -1;
  }
  ~Pty() { close(); }
};

}  // namespace sins::io::test
