// SerialSource against a real pseudo-terminal: the test is the device on the master side,
// QSerialPort opens the slave. For reconnection the source is given a symlink path: the test
// closes the master mid-stream (the slave then fails its reads: ResourceError/ReadError, as an
// unplugged USB adapter does), opens a new pty and re-points the symlink to it; the source must
// retry the same path by itself and resume. (A closed /dev/pts/N cannot be reopened, hence the
// symlink: the path stays, the device behind it is new, as with a re-plugged adapter.)
#include "io/serial/serial_source.hpp"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "pty_pair.hpp"

namespace {

using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::Pty;
using sins::io::test::spinFor;
using sins::io::test::spinUntil;

QByteArray block(int index, int n) {
  QByteArray b;
  for (int i = 0; i < n; ++i)
    b.append(static_cast<char>((index * 131 + i) & 0xFF));
  return b;
}

struct StateLog {
  std::vector<SourceState> states;
  QStringList reasons;
  void attach(DataSource& s) {
    QObject::connect(&s, &DataSource::stateChanged, [this](SourceState st, const QString& why) {
      states.push_back(st);
      reasons << why;
    });
  }
  bool saw(SourceState st) const {
    return std::find(states.begin(), states.end(), st) != states.end();
  }
};

TEST(SerialSourcePty, ReceivesTheStreamAndSendsHostBytes) {
  coreApp();
  Pty pty;
  ASSERT_TRUE(pty.open());
  SerialSettings s;
  s.port = pty.slave_path;
  SerialSource source(s);
  QByteArray got;
  QObject::connect(&source, &DataSource::bytesReceived,
                   [&](const QByteArray& c) { got.append(c); });
  source.start();
  ASSERT_EQ(source.state(), SourceState::Connected) << source.stateReason().toStdString();
  const QByteArray data = block(1, 20000);
  ASSERT_TRUE(pty.write(data));
  EXPECT_TRUE(spinUntil([&] { return got.size() >= data.size(); }, 2000));
  EXPECT_EQ(got, data);
  EXPECT_EQ(source.counters().bytes_received, 20000u);

  ASSERT_TRUE(source.sendToDevice(QByteArray("\xA5\x5A\x01", 3)));
  QByteArray at_device;
  EXPECT_TRUE(spinUntil(
      [&] {
        at_device.append(pty.readAvailable());
        return at_device.size() >= 3;
      },
      1000));
  EXPECT_EQ(at_device, QByteArray("\xA5\x5A\x01", 3));
  source.stop();
  EXPECT_EQ(source.state(), SourceState::Disconnected);
}

TEST(SerialSourcePty, QuietStreamIsStalledThenResumes) {
  coreApp();
  Pty pty;
  ASSERT_TRUE(pty.open());
  SerialSettings s;
  s.port = pty.slave_path;
  s.stall_timeout = std::chrono::milliseconds(150);
  s.watchdog_period = std::chrono::milliseconds(20);
  SerialSource source(s);
  StateLog log;
  log.attach(source);
  source.start();
  ASSERT_EQ(source.state(), SourceState::Connected);
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Stalled; }, 1000));
  EXPECT_NE(source.stateReason().indexOf("no bytes"), -1) << source.stateReason().toStdString();
  EXPECT_EQ(source.counters().stalls, 1u);
  ASSERT_TRUE(pty.write("x"));
  EXPECT_TRUE(spinUntil([&] { return source.state() == SourceState::Connected; }, 1000));
}

TEST(SerialSourcePty, ReconnectsByItselfAfterTheDeviceGoesAwayMidStream) {
  coreApp();
  QTemporaryDir dir;
  const QString link = dir.filePath("ttySINS0");
  Pty first;
  ASSERT_TRUE(first.open());
  ASSERT_TRUE(QFile::link(first.slave_path, link));

  SerialSettings s;
  s.port = link;
  s.reconnect_initial_delay = std::chrono::milliseconds(20);
  s.reconnect_max_delay = std::chrono::milliseconds(80);
  SerialSource source(s);
  StateLog log;
  log.attach(source);
  QByteArray got;
  QObject::connect(&source, &DataSource::bytesReceived,
                   [&](const QByteArray& c) { got.append(c); });
  source.start();
  ASSERT_EQ(source.state(), SourceState::Connected) << source.stateReason().toStdString();

  const QByteArray before = block(2, 5000);
  ASSERT_TRUE(first.write(before));
  ASSERT_TRUE(spinUntil([&] { return got.size() >= before.size(); }, 2000));

  // Unplug: the master goes away. The source must notice through the port's own error.
  first.close();
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Reconnecting; }, 2000))
      << "state " << sourceStateName(source.state()).toStdString();
  EXPECT_EQ(source.counters().link_losses, 1u);
  // Detected by the port's own error (the path still resolves: QSerialPort holds the slave).
  EXPECT_TRUE(source.stateReason().contains("Error:")) << source.stateReason().toStdString();
  std::cout << "link loss reason: " << source.stateReason().toStdString() << "\n";

  // While nothing is behind the path, retries fail and back off; the state stays reconnecting.
  QFile::remove(link);
  spinFor(150);
  EXPECT_EQ(source.state(), SourceState::Reconnecting) << source.stateReason().toStdString();
  EXPECT_GE(source.counters().open_failures, 1u);

  // Re-plug: a new pty behind the same path.
  Pty second;
  ASSERT_TRUE(second.open());
  ASSERT_TRUE(QFile::link(second.slave_path, link));
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Connected; }, 2000))
      << source.stateReason().toStdString();
  EXPECT_EQ(source.counters().reconnects, 1u);

  const QByteArray after = block(3, 5000);
  ASSERT_TRUE(second.write(after));
  ASSERT_TRUE(spinUntil([&] { return got.size() >= before.size() + after.size(); }, 2000));
  EXPECT_EQ(got, before + after);
  EXPECT_TRUE(log.saw(SourceState::Reconnecting));
  EXPECT_EQ(log.states.back(), SourceState::Connected);
}

TEST(SerialSourcePty, MissingPortIsAnErrorWithTheReason) {
  coreApp();
  SerialSettings s;
  s.port = QStringLiteral("/dev/does-not-exist-sins");
  SerialSource source(s);
  source.start();
  EXPECT_EQ(source.state(), SourceState::Error);
  EXPECT_NE(source.stateReason().indexOf("/dev/does-not-exist-sins"), -1);
}

TEST(SerialSource, OffersStandardBaudRatesUpTo921600AndBeyond) {
  const auto& rates = standardBaudRates();
  EXPECT_TRUE(rates.contains(115200));
  EXPECT_TRUE(rates.contains(921600));
  EXPECT_GE(rates.back(), 921600);
}

}  // namespace
