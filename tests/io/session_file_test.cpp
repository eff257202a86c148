#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <random>

#include <gtest/gtest.h>

#include "io/record/session_reader.hpp"
#include "io/record/session_writer.hpp"
#include "io_test_support.hpp"
#include "sins/version.hpp"

namespace {

using namespace sins::io;

struct TestChunk {
  std::int64_t t_ns;
  QByteArray bytes;
};

std::vector<TestChunk> randomChunks(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> size(0, 300), byte(0, 255);
  std::vector<TestChunk> chunks;
  std::int64_t t = 0;
  for (int i = 0; i < n; ++i) {
    TestChunk c;
    t += 1000000 + size(rng) * 1000;
    c.t_ns = t;
    const int len = size(rng);
    for (int k = 0; k < len; ++k)
      c.bytes.append(static_cast<char>(byte(rng)));
    chunks.push_back(c);
  }
  return chunks;
}

QString writeSession(const QString& path, const std::vector<TestChunk>& chunks) {
  SessionWriter w;
  SessionHeader h = makeSessionHeader(kStreamFormatSinsWire, QStringLiteral("test source"));
  h.device_info[QStringLiteral("firmware")] = QStringLiteral("1.2.3");
  EXPECT_TRUE(w.open(path, h)) << w.error().toStdString();
  for (const auto& c : chunks)
    EXPECT_TRUE(w.append(c.t_ns, c.bytes));
  EXPECT_TRUE(w.close()) << w.error().toStdString();
  return path;
}

TEST(SessionFile, RoundTripKeepsHeaderTimesAndBytesExactly) {
  QTemporaryDir dir;
  const auto chunks = randomChunks(200, 1);
  const QString path = writeSession(dir.filePath("a.sinsrec"), chunks);
  SessionReader r;
  ASSERT_TRUE(r.open(path)) << r.error().toStdString();
  EXPECT_EQ(r.header().app_version.toStdString(), sins::kVersion);
  EXPECT_EQ(r.header().app_name.toStdString(), sins::kAppName);
  EXPECT_EQ(r.header().stream_format.toStdString(), kStreamFormatSinsWire);
  EXPECT_EQ(r.header().source_description.toStdString(), "test source");
  EXPECT_EQ(r.header().device_info.value("firmware").toString().toStdString(), "1.2.3");
  EXPECT_TRUE(r.header().start_time_iso8601.endsWith('Z'))
      << r.header().start_time_iso8601.toStdString();
  EXPECT_FALSE(r.truncatedTail());
  EXPECT_EQ(r.trailingBytes(), 0);
  ASSERT_EQ(r.chunks().size(), chunks.size());
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    EXPECT_EQ(r.chunks()[i].host_time_ns, chunks[i].t_ns);
    const auto payload = r.readChunk(i);
    ASSERT_TRUE(payload.has_value()) << r.error().toStdString();
    EXPECT_EQ(*payload, chunks[i].bytes) << "chunk " << i;
  }
  EXPECT_EQ(r.durationNs(), chunks.back().t_ns);
  EXPECT_EQ(r.chunkAtOrAfter(chunks[50].t_ns), 50u);
  EXPECT_EQ(r.chunkAtOrAfter(chunks[50].t_ns + 1), 51u);
}

TEST(SessionFile, FileCutAnywhereInTheLastChunkReadsEveryWholeChunk) {
  QTemporaryDir dir;
  auto chunks = randomChunks(5, 2);
  chunks.back().bytes = QByteArray(40, 'x');
  const QString path = writeSession(dir.filePath("a.sinsrec"), chunks);
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QByteArray whole = f.readAll();
  const qsizetype last_size = kSessionChunkOverheadBytes + 40;
  for (qsizetype cut = 1; cut < last_size; ++cut) {
    const QString cut_path = dir.filePath(QStringLiteral("cut%1.sinsrec").arg(cut));
    QFile out(cut_path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(whole.left(whole.size() - cut));
    out.close();
    SessionReader r;
    ASSERT_TRUE(r.open(cut_path)) << r.error().toStdString();
    EXPECT_TRUE(r.truncatedTail());
    EXPECT_EQ(r.trailingBytes(), last_size - cut);
    ASSERT_EQ(r.chunks().size(), 4u);
    EXPECT_EQ(*r.readChunk(3), chunks[3].bytes);
  }
}

TEST(SessionFile, CorruptChunkIsReportedNotReturned) {
  QTemporaryDir dir;
  const auto chunks = randomChunks(3, 3);
  const QString path = writeSession(dir.filePath("a.sinsrec"), chunks);
  SessionReader probe;
  ASSERT_TRUE(probe.open(path));
  const qint64 offset = probe.chunks()[1].payload_offset;
  ASSERT_GT(chunks[1].bytes.size(), 0);
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadWrite));
    f.seek(offset);
    char c = 0;
    f.getChar(&c);
    f.seek(offset);
    f.putChar(static_cast<char>(c ^ 0x01));
  }
  SessionReader r;
  ASSERT_TRUE(r.open(path));
  EXPECT_TRUE(r.readChunk(0).has_value());
  EXPECT_FALSE(r.readChunk(1).has_value());
  EXPECT_NE(r.error().indexOf("CRC"), -1) << r.error().toStdString();
  QString error;
  EXPECT_FALSE(readSessionStream(path, &error).has_value());
  EXPECT_FALSE(error.isEmpty());
}

TEST(SessionFile, RejectsFilesThatAreNotSessionsWithAClearError) {
  QTemporaryDir dir;
  const QString path = dir.filePath("x.csv");
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("t,gx,gy,gz,ax,ay,az,mx,my,mz\n");
  }
  SessionReader r;
  EXPECT_FALSE(r.open(path));
  EXPECT_NE(r.error().indexOf("bad magic"), -1) << r.error().toStdString();
  EXPECT_FALSE(r.open(dir.filePath("missing.sinsrec")));
  EXPECT_NE(r.error().indexOf("cannot open"), -1);

  // A future format version is refused, not misread.
  const QString v2 = writeSession(dir.filePath("v2.sinsrec"), randomChunks(1, 4));
  {
    QFile f(v2);
    ASSERT_TRUE(f.open(QIODevice::ReadWrite));
    f.seek(8);
    f.putChar(2);
  }
  EXPECT_FALSE(r.open(v2));
  EXPECT_NE(r.error().indexOf("version 2"), -1) << r.error().toStdString();
}

TEST(SessionFile, ConcatenatedStreamEqualsTheInput) {
  QTemporaryDir dir;
  const auto chunks = randomChunks(50, 5);
  const QString path = writeSession(dir.filePath("a.sinsrec"), chunks);
  QByteArray expected;
  for (const auto& c : chunks)
    expected.append(c.bytes);
  QString error;
  SessionHeader header;
  const auto stream = readSessionStream(path, &error, &header);
  ASSERT_TRUE(stream.has_value()) << error.toStdString();
  EXPECT_EQ(*stream, expected);
  EXPECT_EQ(header.format_version, 1);
}

}  // namespace
