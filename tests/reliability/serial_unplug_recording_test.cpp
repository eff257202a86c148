// Fault: the serial device (a pseudo-terminal) vanishes mid-stream and comes back while the
// session is being recorded. Expected: state `reconnecting` with a reason, automatic
// reconnection on the same path, no crash, and a session file that holds every byte before the
// gap and every byte after it; the decoded samples before and after are complete.
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include "io/record/recorder.hpp"
#include "io/record/session_reader.hpp"
#include "io/serial/serial_source.hpp"
#include "io/wire/binary_decoder.hpp"
#include "reliability_support.hpp"

namespace {

using namespace sins::io;
using namespace sins::reliability;

TEST(SerialUnplugRecording, RecordingIsIntactUpToTheGapAndContinuesAfterReconnection) {
  coreApp();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString link = dir.filePath("ttySINS0");
  const QString session_path = dir.filePath("unplug.sinsrec");

  Pty first;
  ASSERT_TRUE(first.open());
  ASSERT_TRUE(QFile::link(first.slave_path, link));

  SerialSettings s;
  s.port = link;
  s.reconnect_initial_delay = std::chrono::milliseconds(20);
  s.reconnect_max_delay = std::chrono::milliseconds(80);
  SerialSource source(s);
  std::vector<SourceState> states;
  QObject::connect(&source, &DataSource::stateChanged,
                   [&](SourceState st, const QString&) { states.push_back(st); });
  std::size_t imu = 0;
  std::size_t mag = 0;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    imu += b.imu.size();
    mag += b.mag.size();
  });
  Recorder recorder(nullptr, std::chrono::milliseconds(100));
  ASSERT_TRUE(
      recorder.start(session_path, makeSessionHeader(kStreamFormatSinsWire, source.description())))
      << recorder.error().toStdString();
  QObject::connect(&source, &DataSource::bytesReceived, &recorder, &Recorder::append);

  source.start();
  ASSERT_EQ(source.state(), SourceState::Connected) << source.stateReason().toStdString();

  // 400 samples before the unplug, 400 after: DATA_CNTR continues across the gap, as a device
  // that kept running while the cable was out would not (the gap shows as lost samples there).
  const QByteArray before = deviceFrames(0, 400);
  const QByteArray after = deviceFrames(400, 400);
  ASSERT_TRUE(first.write(before));
  ASSERT_TRUE(spinUntil(
      [&] { return source.counters().bytes_received >= std::uint64_t(before.size()); }, 3000));

  first.close();  // unplug
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Reconnecting; }, 3000));
  EXPECT_FALSE(source.stateReason().isEmpty());
  EXPECT_TRUE(recorder.isRecording()) << "the recording survives the link loss";
  QFile::remove(link);
  spinFor(100);

  Pty second;  // re-plug behind the same path
  ASSERT_TRUE(second.open());
  ASSERT_TRUE(QFile::link(second.slave_path, link));
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Connected; }, 3000))
      << source.stateReason().toStdString();
  ASSERT_TRUE(second.write(after));
  ASSERT_TRUE(spinUntil(
      [&] {
        return source.counters().bytes_received >= std::uint64_t(before.size() + after.size());
      },
      3000));
  ASSERT_TRUE(spinUntil([&] { return imu >= 800; }, 2000));
  source.stop();
  ASSERT_TRUE(recorder.stop()) << recorder.error().toStdString();

  EXPECT_EQ(imu, 800u);
  EXPECT_EQ(mag, 200u);
  EXPECT_EQ(source.counters().reconnects, 1u);
  EXPECT_EQ(source.decoderCounters().crc_errors, 0u);
  EXPECT_NE(std::find(states.begin(), states.end(), SourceState::Reconnecting), states.end());

  // The file holds exactly the bytes before the gap followed by the bytes after it.
  QString error;
  const auto stream = readSessionStream(session_path, &error);
  ASSERT_TRUE(stream.has_value()) << error.toStdString();
  EXPECT_EQ(stream->size(), before.size() + after.size());
  EXPECT_TRUE(*stream == before + after);
  sins::wire::BinaryDecoder replay;
  std::vector<sins::wire::Event> events;
  replay.feed(reinterpret_cast<const std::uint8_t*>(stream->constData()),
              static_cast<std::size_t>(stream->size()), events);
  EXPECT_EQ(replay.counters().imu_samples, 800u);
  EXPECT_EQ(replay.counters().lost_samples, 0u);
}

}  // namespace
