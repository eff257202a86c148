// Faults while recording, each in a forked child process that runs the real acquisition
// (SimulatedDeviceSource -> decoder, bytes -> Recorder):
//  * disk full / write error: RLIMIT_FSIZE with SIGXFSZ ignored makes write(2) fail with EFBIG.
//    Expected: recordingFailed with a clear message, acquisition goes on (samples keep being
//    decoded), no partial file is left and the previous file at the path is byte-identical
//    (the one output rule, docs/headless.md).
//  * the app killed (SIGKILL) mid-recording. Expected: the temporary session file
//    ("<path>.partial-XXXXXX") opens and replays everything up to the last flush, with no
//    corrupt data.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <cstdlib>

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
  const QByteArray previous("the previous recording");
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly) && f.write(previous) == previous.size());
  }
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
    report(fd, "stop_ok", recorder.stop() ? 1 : 0);
    return 0;
  }));
  child.readAll();
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "child died, status " << status;
  ASSERT_EQ(WEXITSTATUS(status), 0);

  const std::string error = child.value("error");
  EXPECT_FALSE(error.empty()) << "the write error must be reported";
  std::cout << "recording error: " << error << "\n";
  // The OS's reason, the file and the byte reached, not "Unknown error".
  const std::string head = "cannot write '" + path.toStdString() + "': write stopped at byte ";
  EXPECT_EQ(error.rfind(head, 0), 0u) << error;
  EXPECT_NE(error.find(": File too large; the previous file is unchanged"), std::string::npos)
      << error;
  const long long reached = std::atoll(error.c_str() + head.size());
  EXPECT_GT(reached, 100 * 1024);
  EXPECT_LE(reached, static_cast<long long>(kLimit));
  EXPECT_EQ(child.number("recording"), 0);
  EXPECT_EQ(child.number("stop_ok"), 0);  // stop() after the failure still says so
  // Acquisition continued: many more samples were decoded after the recording failed.
  ASSERT_GT(child.number("imu_at_failure"), 0);
  EXPECT_GT(child.number("imu_total"), child.number("imu_at_failure") + 10000);
  EXPECT_EQ(child.number("lost"), 0);

  // No partial file; the previous recording is byte-identical.
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"limited.sinsrec"});
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), previous);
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
  // Nothing was renamed into place; the temporary file holds the session.
  EXPECT_FALSE(QFileInfo::exists(path));
  const QStringList partial =
      QDir(dir.path()).entryList({QStringLiteral("killed.sinsrec.partial-*")}, QDir::Files);
  ASSERT_EQ(partial.size(), 1) << partial.join(' ').toStdString();
  const QString kept = dir.filePath(partial.front());
  SessionReader reader;
  ASSERT_TRUE(reader.open(kept)) << reader.error().toStdString();
  EXPECT_EQ(reader.header().stream_format, QString(kStreamFormatSinsWire));
  EXPECT_GE(QFileInfo(kept).size(), flushed) << "everything flushed before the kill is there";
  QString read_error;
  const auto stream = readSessionStream(kept, &read_error);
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
