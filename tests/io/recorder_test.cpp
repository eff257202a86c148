#include "io/record/recorder.hpp"

#include <QBuffer>
#include <QFileInfo>
#include <QTemporaryDir>

#include <sys/resource.h>
#include <csignal>

#include <gtest/gtest.h>

#include "io/record/session_reader.hpp"
#include "io/source/io_device_source.hpp"
#include "io_test_support.hpp"

namespace {

using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::spinUntil;

TEST(Recorder, FlushesWithinASecondWithoutBeingStopped) {
  coreApp();
  QTemporaryDir dir;
  const QString path = dir.filePath("live.sinsrec");
  Recorder rec;  // default flush period
  ASSERT_TRUE(rec.start(path, makeSessionHeader(kStreamFormatAuto, "test")));
  rec.append(QByteArray("first chunk"));
  // Another reader (as after a crash) sees the chunk once the flush timer ran.
  const bool seen = spinUntil(
      [&] {
        SessionReader r;
        return r.open(path) && r.chunks().size() == 1;
      },
      1000);
  EXPECT_TRUE(seen) << "not on disk within 1 s";
  SessionReader r;
  ASSERT_TRUE(r.open(path));
  ASSERT_EQ(r.chunks().size(), 1u);
  EXPECT_EQ(*r.readChunk(0), QByteArray("first chunk"));
  EXPECT_TRUE(rec.stop());
}

// The process file size limit makes write(2) fail with EFBIG (SIGXFSZ ignored): the recorder
// reports it once, acquisition goes on, and the file keeps everything up to the limit.
TEST(Recorder, WriteErrorIsReportedAcquisitionContinuesFileKeepsThePrefix) {
  coreApp();
  QTemporaryDir dir;
  const QString path = dir.filePath("limited.sinsrec");
  QByteArray stream;
  for (int i = 0; i < 200000; ++i)
    stream.append(static_cast<char>(i * 7));
  QBuffer buffer;
  buffer.setData(stream);
  ASSERT_TRUE(buffer.open(QIODevice::ReadOnly));
  IoDeviceSource source(&buffer, 1000);
  Recorder rec;
  QStringList errors;
  QObject::connect(&source, &DataSource::bytesReceived, &rec, &Recorder::append);
  QObject::connect(&rec, &Recorder::recordingFailed, [&](const QString& e) { errors << e; });
  QByteArray delivered;
  QObject::connect(&source, &DataSource::bytesReceived, [&](const QByteArray& c) {
    delivered.append(c);
    rec.flush();  // flush per chunk so the limit is hit mid-stream
  });

  constexpr rlim_t kLimit = 50000;
  ASSERT_TRUE(rec.start(path, makeSessionHeader(kStreamFormatAuto, "test")));
  struct rlimit old_limit {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  struct rlimit limit = old_limit;
  limit.rlim_cur = kLimit;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  source.start();
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_EQ(delivered, stream) << "acquisition must continue after the recording failed";
  EXPECT_EQ(source.state(), SourceState::Finished);
  ASSERT_EQ(errors.size(), 1);
  // The OS's reason (EFBIG), the file and how far it got; never Qt's "Unknown error" of a short
  // write.
  const qint64 size = QFileInfo(path).size();
  EXPECT_EQ(errors[0], QStringLiteral("write to session file %1 failed at byte %2: File too large")
                           .arg(path)
                           .arg(size));
  EXPECT_FALSE(rec.isRecording());
  EXPECT_LE(size, static_cast<qint64>(kLimit));

  SessionReader r;
  ASSERT_TRUE(r.open(path)) << r.error().toStdString();
  ASSERT_GT(r.chunks().size(), 40u);
  QByteArray recorded;
  for (std::size_t i = 0; i < r.chunks().size(); ++i)
    recorded.append(*r.readChunk(i));
  EXPECT_EQ(recorded, stream.left(recorded.size()));
}

// /dev/full fails every write(2) with ENOSPC: a full disk, reported as such.
TEST(Recorder, FullDiskIsReportedAsNoSpaceLeftOnDevice) {
  coreApp();
  if (!QFileInfo::exists(QStringLiteral("/dev/full")))
    GTEST_SKIP() << "no /dev/full";
  Recorder rec;
  EXPECT_FALSE(rec.start(QStringLiteral("/dev/full"), makeSessionHeader(kStreamFormatAuto, "t")));
  EXPECT_EQ(
      rec.error(),
      QStringLiteral("write to session file /dev/full failed at byte 0: No space left on device"));
}

TEST(Recorder, UnwritablePathFailsAtStartWithTheReason) {
  coreApp();
  Recorder rec;
  EXPECT_FALSE(rec.start("/nonexistent-dir/x.sinsrec", makeSessionHeader(kStreamFormatAuto, "t")));
  EXPECT_NE(rec.error().indexOf("/nonexistent-dir/x.sinsrec"), -1);
}

}  // namespace
