#include "io/record/recorder.hpp"

#include <QBuffer>
#include <QDir>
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
  // Another reader (as after a crash) sees the chunk in the temporary file once the flush timer
  // ran; the target appears only when the recording stops.
  const QString partial = rec.temporaryPath();
  EXPECT_TRUE(partial.startsWith(path + ".partial-")) << partial.toStdString();
  const bool seen = spinUntil(
      [&] {
        SessionReader r;
        return r.open(partial) && r.chunks().size() == 1;
      },
      1000);
  EXPECT_TRUE(seen) << "not on disk within 1 s";
  EXPECT_FALSE(QFileInfo::exists(path));
  EXPECT_TRUE(rec.stop());
  SessionReader r;
  ASSERT_TRUE(r.open(path));
  ASSERT_EQ(r.chunks().size(), 1u);
  EXPECT_EQ(*r.readChunk(0), QByteArray("first chunk"));
  EXPECT_FALSE(QFileInfo::exists(partial));
}

// The process file size limit makes write(2) fail with EFBIG (SIGXFSZ ignored): the recorder
// reports it once, acquisition goes on, and no partial file is left (docs/headless.md).
TEST(Recorder, WriteErrorIsReportedAcquisitionContinuesNoPartialFileIsLeft) {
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
  ASSERT_EQ(errors[0].left(errors[0].indexOf(QStringLiteral(" at byte "))),
            QStringLiteral("cannot write '%1': write stopped").arg(path));
  EXPECT_TRUE(errors[0].endsWith(QStringLiteral(": File too large; no file was created")))
      << errors[0].toStdString();
  EXPECT_FALSE(rec.isRecording());
  EXPECT_FALSE(rec.stop());
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList());
}

// A device is never replaced by a rename (the full disk itself: tests/io/output_file_test.cpp).
TEST(Recorder, ADeviceAsTargetIsRefusedAndLeftAlone) {
  coreApp();
  if (!QFileInfo::exists(QStringLiteral("/dev/full")))
    GTEST_SKIP() << "no /dev/full";
  Recorder rec;
  EXPECT_FALSE(rec.start(QStringLiteral("/dev/full"), makeSessionHeader(kStreamFormatAuto, "t")));
  EXPECT_EQ(rec.error(), QStringLiteral("cannot write '/dev/full': it is not a regular file; the "
                                        "previous file is unchanged"));
  EXPECT_TRUE(QFileInfo(QStringLiteral("/dev/full")).exists());
}

TEST(Recorder, UnwritablePathFailsAtStartWithTheReason) {
  coreApp();
  Recorder rec;
  EXPECT_FALSE(rec.start("/nonexistent-dir/x.sinsrec", makeSessionHeader(kStreamFormatAuto, "t")));
  EXPECT_NE(rec.error().indexOf("/nonexistent-dir/x.sinsrec"), -1);
}

}  // namespace
