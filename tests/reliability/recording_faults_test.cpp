// Faults while recording, each in a forked child process that runs the real acquisition
// (SimulatedDeviceSource -> decoder, bytes -> Recorder):
//  * disk full / write error: RLIMIT_FSIZE with SIGXFSZ ignored makes write(2) fail with EFBIG.
//    Expected: recordingFailed with a clear message, acquisition goes on (samples keep being
//    decoded), and the file holds a clean, continuous prefix of the stream.
//  * the app killed (SIGKILL) mid-recording. Expected: the session file opens and replays
//    everything up to the last flush, with no corrupt data.
#include <QFileInfo>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <csignal>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "io/record/recorder.hpp"
#include "io/record/session_reader.hpp"
#include "io/simdev/simulated_device_source.hpp"
#include "io/wire/binary_decoder.hpp"
#include "reliability_support.hpp"

namespace {

using namespace sins::io;
using namespace sins::reliability;

SimulatedSourceSettings device2kHz(double speed) {
  SimulatedSourceSettings s;
  s.device.scenario = sins::sim::scenarioDefaults("static");
  s.device.scenario.duration_s = 3600.0;
  s.device.device.dec_rate = 0;  // 2000 SPS
  s.device.seed = 3;
  s.device.loop = false;
  s.speed = speed;
  s.tick_ms = 10;
  s.fast_step_s = 0.05;
  return s;
}

/// Decodes a recorded stream; the DATA_CNTR sequence must be unbroken from the first sample.
struct Replayed {
  std::uint64_t imu = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t lost = 0;
  bool continuous = true;
};
Replayed replay(const QByteArray& stream) {
  sins::wire::BinaryDecoder d;
  std::vector<sins::wire::Event> events;
  d.feed(reinterpret_cast<const std::uint8_t*>(stream.constData()),
         static_cast<std::size_t>(stream.size()), events);
  Replayed r;
  int prev = -1;
  for (const auto& e : events) {
    if (const auto* imu = std::get_if<sins::wire::ImuEvent>(&e)) {
      if (prev >= 0 && static_cast<std::uint16_t>(prev + 1) != imu->sample.data_counter)
        r.continuous = false;
      prev = imu->sample.data_counter;
    }
  }
  r.imu = d.counters().imu_samples;
  r.crc_errors = d.counters().crc_errors;
  r.lost = d.counters().lost_samples;
  return r;
}

TEST(RecordingFaults, FileSizeLimitStopsTheRecordingWithAClearErrorAcquisitionContinues) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("limited.sinsrec");
  constexpr rlim_t kLimit = 200 * 1024;

  ChildProcess child;
  ASSERT_TRUE(child.start([&](int fd) {
    std::signal(SIGXFSZ, SIG_IGN);  // as a real full disk: write(2) fails, no signal kills us
    struct rlimit limit {};
    getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = kLimit;
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0)
      return 10;
    coreApp();
    // Paced (8x real time), so the recorder's flush timer runs as it does in the app.
    SimulatedDeviceSource source(device2kHz(8.0));
    Recorder recorder(nullptr, std::chrono::milliseconds(50));
    if (!recorder.start(path, makeSessionHeader(kStreamFormatSinsWire, source.description())))
      return 11;
    QObject::connect(&source, &DataSource::bytesReceived, &recorder, &Recorder::append);
    QString failure;
    long long imu = 0;
    long long imu_at_failure = -1;
    QObject::connect(&recorder, &Recorder::recordingFailed, [&](const QString& e) {
      failure = e;
      imu_at_failure = imu;
    });
    QByteArray delivered;
    QObject::connect(&source, &DataSource::bytesReceived,
                     [&](const QByteArray& c) { delivered.append(c); });
    QObject::connect(&source, &DataSource::samplesDecoded,
                     [&](const SampleBatch& b) { imu += static_cast<long long>(b.imu.size()); });
    source.start();
    // Run well past the limit: ~1 MiB of stream at 2 kHz is about 30 s of device time.
    spinUntil([&] { return delivered.size() > 5 * static_cast<qsizetype>(kLimit); }, 20000);
    source.stop();
    report(fd, "error", failure.toStdString());
    report(fd, "recording", recorder.isRecording() ? 1 : 0);
    report(fd, "imu_total", imu);
    report(fd, "imu_at_failure", imu_at_failure);
    report(fd, "lost", static_cast<long long>(source.decoderCounters().lost_samples));
    // The recorded bytes are exactly a prefix of what was delivered.
    QString read_error;
    const auto stream = readSessionStream(path, &read_error);
    report(fd, "prefix_ok", stream && !stream->isEmpty() && delivered.startsWith(*stream) ? 1 : 0);
    return 0;
  }));
  child.readAll();
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "child died, status " << status;
  ASSERT_EQ(WEXITSTATUS(status), 0);

  const std::string error = child.value("error");
  EXPECT_FALSE(error.empty()) << "the write error must be reported";
  std::cout << "recording error: " << error << "\n";
  // The OS's reason, the file and the byte offset reached (the file's size), not "Unknown error".
  const std::string expected = "write to session file " + path.toStdString() + " failed at byte " +
                               std::to_string(QFileInfo(path).size()) + ": File too large";
  EXPECT_EQ(error, expected);
  EXPECT_EQ(child.number("recording"), 0);
  // Acquisition continued: many more samples were decoded after the recording failed.
  ASSERT_GT(child.number("imu_at_failure"), 0);
  EXPECT_GT(child.number("imu_total"), child.number("imu_at_failure") + 10000);
  EXPECT_EQ(child.number("lost"), 0);
  EXPECT_EQ(child.number("prefix_ok"), 1);

  // The parent's own check of the file: under the limit, opens, decodes clean and continuous.
  EXPECT_LE(QFileInfo(path).size(), static_cast<qint64>(kLimit));
  coreApp();
  QString read_error;
  const auto stream = readSessionStream(path, &read_error);
  ASSERT_TRUE(stream.has_value()) << read_error.toStdString();
  const Replayed r = replay(*stream);
  EXPECT_GT(r.imu, 1000u);
  EXPECT_EQ(r.crc_errors, 0u);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_TRUE(r.continuous);
}

TEST(RecordingFaults, KilledWhileRecordingLeavesASessionThatReplaysUpToTheLastFlush) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("killed.sinsrec");

  ChildProcess child;
  ASSERT_TRUE(child.start([&](int fd) {
    coreApp();
    SimulatedDeviceSource source(device2kHz(4.0));  // 8000 samples per wall second
    Recorder recorder(nullptr, std::chrono::milliseconds(200));
    if (!recorder.start(path, makeSessionHeader(kStreamFormatSinsWire, source.description())))
      return 11;
    QObject::connect(&source, &DataSource::bytesReceived, &recorder, &Recorder::append);
    source.start();
    // Report what is known to be on disk; the parent kills us at some point after that.
    long long reported = -1;
    spinUntil(
        [&] {
          if (recorder.bytesWritten() != reported) {
            reported = recorder.bytesWritten();
            report(fd, "written", reported);
          }
          return false;
        },
        30000);
    return 12;  // not reached: killed
  }));
  // Wait until at least a few flushes have reached the file, then kill without warning.
  while (child.number("written") < 100 * 1024 && child.readSome()) {
  }
  const long long flushed = child.number("written");
  child.kill(SIGKILL);
  const int status = child.wait();
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(flushed, 100 * 1024);

  coreApp();
  SessionReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error().toStdString();
  EXPECT_EQ(reader.header().stream_format, QString(kStreamFormatSinsWire));
  EXPECT_GE(QFileInfo(path).size(), flushed) << "everything flushed before the kill is there";
  QString read_error;
  const auto stream = readSessionStream(path, &read_error);
  ASSERT_TRUE(stream.has_value()) << read_error.toStdString();
  const Replayed r = replay(*stream);
  // At ~30 bytes per 2 kHz sample (IMU16 + 1/20 MAG), 100 KiB is > 3000 samples.
  EXPECT_GT(r.imu, 3000u);
  EXPECT_EQ(r.crc_errors, 0u);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_TRUE(r.continuous);
  std::cout << "killed after " << flushed << " bytes flushed; replayed " << r.imu
            << " IMU samples, truncated tail " << reader.truncatedTail() << "\n";
}

}  // namespace
