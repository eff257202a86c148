#include "io/source/io_device_source.hpp"

#include <QBuffer>

#include <gtest/gtest.h>

#include "io_test_support.hpp"

namespace {

using sins::io::IoDeviceSource;
using sins::io::SourceState;
using sins::io::test::coreApp;

QByteArray patternBytes(int n) {
  QByteArray b;
  for (int i = 0; i < n; ++i)
    b.append(static_cast<char>((i * 37 + 11) & 0xFF));
  return b;
}

TEST(IoDeviceSource, DeliversEveryByteInBoundedChunksAndFinishesAtEnd) {
  coreApp();
  const QByteArray data = patternBytes(1000);
  for (qint64 chunk : {qint64{1}, qint64{7}, qint64{64}, qint64{65536}}) {
    QBuffer buffer;
    buffer.setData(data);
    ASSERT_TRUE(buffer.open(QIODevice::ReadOnly));
    IoDeviceSource source(&buffer, chunk);
    QByteArray got;
    qint64 largest = 0;
    QObject::connect(&source, &IoDeviceSource::bytesReceived, [&](const QByteArray& c) {
      got.append(c);
      largest = std::max<qint64>(largest, c.size());
    });
    source.start();
    EXPECT_EQ(got, data) << "chunk " << chunk;
    EXPECT_LE(largest, chunk);
    EXPECT_EQ(source.state(), SourceState::Finished);
    EXPECT_EQ(source.counters().bytes_received, 1000u);
    EXPECT_EQ(source.counters().chunks_received,
              static_cast<std::uint64_t>((1000 + chunk - 1) / chunk));
  }
}

TEST(IoDeviceSource, UnreadableDeviceIsAnErrorWithAReason) {
  coreApp();
  QBuffer closed;
  IoDeviceSource source(&closed);
  source.start();
  EXPECT_EQ(source.state(), SourceState::Error);
  EXPECT_FALSE(source.stateReason().isEmpty());
}

TEST(IoDeviceSource, SendsHostBytesToAWritableDevice) {
  coreApp();
  QBuffer buffer;
  ASSERT_TRUE(buffer.open(QIODevice::ReadWrite));
  IoDeviceSource source(&buffer);
  EXPECT_FALSE(source.sendToDevice("x")) << "not started";
  source.start();
  EXPECT_TRUE(source.sendToDevice(QByteArray("\x01\x02\x03", 3)));
  EXPECT_EQ(buffer.data(), QByteArray("\x01\x02\x03", 3));
  EXPECT_EQ(source.counters().bytes_sent, 3u);
}

TEST(SourceState, NamesAreHumanReadable) {
  EXPECT_EQ(sins::io::sourceStateName(SourceState::Reconnecting).toStdString(), "reconnecting");
  EXPECT_EQ(sins::io::sourceStateName(SourceState::Stalled).toStdString(), "stalled");
}

}  // namespace
