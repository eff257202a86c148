#include "io/replay/replay_source.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include "io/record/session_writer.hpp"
#include "io_test_support.hpp"

namespace {

using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::spinFor;
using sins::io::test::spinUntil;

// 10 chunks, 30 ms apart: chunk i holds 10 bytes of value i; duration 270 ms.
QString writeTimedSession(const QTemporaryDir& dir, QByteArray* all) {
  const QString path = dir.filePath("timed.sinsrec");
  SessionWriter w;
  EXPECT_TRUE(w.open(path, makeSessionHeader(kStreamFormatSinsWire, "test")));
  for (int i = 0; i < 10; ++i) {
    const QByteArray c(10, static_cast<char>(i));
    w.append(std::int64_t{i} * 30000000, c);
    all->append(c);
  }
  EXPECT_TRUE(w.close());
  return path;
}

struct Capture {
  QByteArray bytes;
  int chunks = 0;
  void attach(ReplaySource& s) {
    QObject::connect(&s, &DataSource::bytesReceived, [this](const QByteArray& c) {
      bytes.append(c);
      ++chunks;
    });
  }
};

TEST(ReplaySource, AsFastAsPossibleDeliversTheExactStreamAndFinishes) {
  coreApp();
  QTemporaryDir dir;
  QByteArray all;
  ReplaySource replay({writeTimedSession(dir, &all), 0.0});
  Capture cap;
  cap.attach(replay);
  replay.start();
  ASSERT_TRUE(spinUntil([&] { return replay.state() == SourceState::Finished; }, 2000));
  EXPECT_EQ(cap.bytes, all);
  EXPECT_EQ(cap.chunks, 10);
  EXPECT_EQ(replay.header().stream_format.toStdString(), kStreamFormatSinsWire);
  EXPECT_NEAR(replay.durationS(), 0.27, 1e-12);
}

TEST(ReplaySource, RealTimeKeepsTheRecordedPaceAndTimesNIsFaster) {
  coreApp();
  QTemporaryDir dir;
  QByteArray all;
  const QString path = writeTimedSession(dir, &all);
  for (double speed : {1.0, 9.0}) {
    ReplaySource replay({path, speed});
    Capture cap;
    cap.attach(replay);
    QElapsedTimer t;
    t.start();
    replay.start();
    ASSERT_TRUE(spinUntil([&] { return replay.state() == SourceState::Finished; }, 3000));
    const double elapsed_s = t.elapsed() * 1e-3;
    EXPECT_EQ(cap.bytes, all);
    // The last chunk is due at 0.27 s / speed; never earlier.
    EXPECT_GE(elapsed_s, 0.27 / speed - 0.002) << "speed " << speed;
    if (speed > 1.0) {
      EXPECT_LT(elapsed_s, 0.27) << "x9 must beat real time";
    }
  }
}

TEST(ReplaySource, PauseHoldsTheStreamAndResumeContinuesIt) {
  coreApp();
  QTemporaryDir dir;
  QByteArray all;
  ReplaySource replay({writeTimedSession(dir, &all), 1.0});
  Capture cap;
  cap.attach(replay);
  replay.start();
  ASSERT_TRUE(spinUntil([&] { return cap.chunks >= 2; }, 1000));
  replay.pause();
  EXPECT_EQ(replay.state(), SourceState::Paused);
  const int at_pause = cap.chunks;
  spinFor(150);
  EXPECT_EQ(cap.chunks, at_pause) << "a paused replay delivered data";
  replay.resume();
  ASSERT_TRUE(spinUntil([&] { return replay.state() == SourceState::Finished; }, 2000));
  EXPECT_EQ(cap.bytes, all);
}

TEST(ReplaySource, SeekJumpsToTheFirstChunkAtThatTime) {
  coreApp();
  QTemporaryDir dir;
  QByteArray all;
  ReplaySource replay({writeTimedSession(dir, &all), 1.0});
  Capture cap;
  cap.attach(replay);
  replay.start();
  replay.pause();
  cap.bytes.clear();
  replay.seek(0.200);  // chunk 7 is at 210 ms
  replay.setSpeed(0.0);
  replay.resume();
  ASSERT_TRUE(spinUntil([&] { return replay.state() == SourceState::Finished; }, 2000));
  ASSERT_FALSE(cap.bytes.isEmpty());
  EXPECT_EQ(cap.bytes.left(10), QByteArray(10, static_cast<char>(7)));
  EXPECT_EQ(cap.bytes, all.right(30));
}

TEST(ReplaySource, PlaysAFileThatIsNotASessionAsARawStream) {
  coreApp();
  QTemporaryDir dir;
  const QString path = dir.filePath("raw.txt");
  QByteArray text;
  for (int i = 0; i < 500; ++i)
    text.append("Raw:1,2,8192,0,0,0,100,200,300\r\n");
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
  }
  ReplaySource replay({path, 0.0, 1000});
  Capture cap;
  cap.attach(replay);
  replay.start();
  ASSERT_TRUE(spinUntil([&] { return replay.state() == SourceState::Finished; }, 2000));
  EXPECT_FALSE(replay.isSession());
  EXPECT_EQ(cap.bytes, text);
}

TEST(ReplaySource, CorruptSessionHeaderIsAnError) {
  coreApp();
  QTemporaryDir dir;
  const QString path = dir.filePath("bad.sinsrec");
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray("SINSREC\0\x01\x00\x00\x00\xff\xff\xff\x7f", 16));
  }
  ReplaySource replay({path, 0.0});
  replay.start();
  EXPECT_EQ(replay.state(), SourceState::Error);
  EXPECT_NE(replay.stateReason().indexOf("implausible"), -1) << replay.stateReason().toStdString();
}

}  // namespace
