// The live sources decode text streams too: MotionCal/Adafruit Raw: lines (\n, \r\n or \r line
// ends) and CSV text, detected automatically or forced, through the same DataSource delivery the
// GUI and `--headless monitor` use. Driven by a QBuffer (IoDeviceSource, any chunking) and by a
// real pseudo-terminal (SerialSource). Raw: lines carry no time: line k gets t = k / rate.
#include <QBuffer>

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "io/serial/serial_source.hpp"
#include "io/source/io_device_source.hpp"
#include "io/wire/frame_writer.hpp"
#include "io/wire/raw_text.hpp"
#include "io_test_support.hpp"
#include "pty_pair.hpp"

namespace {

using namespace sins;
using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::spinUntil;

/// The nine counts of line k (varied per line so a lost, repeated or reordered line shows).
wire::RawCounts countsOf(int k) {
  wire::RawCounts c;
  c.accel = {k % 97 - 40, -(k % 31), 8192 + k % 13};
  c.gyro = {k % 50 - 25, 3 * (k % 7), -(k % 11)};
  c.mag = {200 + k % 10, -150 + k % 3, 430 - k % 17};
  return c;
}

/// Line k without its line end.
std::string rawLine(int k) {
  const wire::RawCounts c = countsOf(k);
  std::string s = "Raw:";
  for (const auto* group : {&c.accel, &c.gyro, &c.mag})
    for (std::int32_t v : *group)
      s += std::to_string(v) + ",";
  s.pop_back();
  return s;
}

std::string rawText(int n, const std::string& ending) {
  std::string s;
  for (int k = 0; k < n; ++k)
    s += rawLine(k) + ending;
  return s;
}

/// Raw: lines ending in \n, \r\n and \r in turn (as a flaky terminal program might send).
std::string rawTextMixedEndings(int n) {
  const char* endings[] = {"\n", "\r\n", "\r"};
  std::string s;
  for (int k = 0; k < n; ++k)
    s += rawLine(k) + endings[k % 3];
  return s;
}

/// Project CSV text: IMU rows at 200 Hz, a magnetometer row every 4th.
std::string csvText(int n) {
  std::string s = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
  char line[160];
  for (int k = 0; k < n; ++k) {
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,,,\n", k * 0.005,
                  0.001 * k, -0.002, 0.003, 0.1, -0.2, 9.8 + 0.001 * k);
    s += line;
    if (k % 4 == 0) {
      std::snprintf(line, sizeof line, "%.3f,,,,,,,%.2f,%.2f,%.2f\n", k * 0.005, 20.0 + k * 0.01,
                    -5.0, -40.0);
      s += line;
    }
  }
  return s;
}

struct Collected {
  std::vector<ImuSample> imu;
  std::vector<MagSample> mag;
  wire::DecoderCounters decoder;
};

/// Feeds `data` through an IoDeviceSource in chunks of `chunk` bytes.
Collected viaBuffer(const QByteArray& data, qint64 chunk, const wire::StreamDecoderParams& params,
                    wire::StreamFormat* format_after = nullptr) {
  coreApp();
  QBuffer buffer;
  buffer.setData(data);
  buffer.open(QIODevice::ReadOnly);
  IoDeviceSource source(&buffer, chunk);
  source.setStreamDecoderParams(params);
  Collected got;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    got.imu.insert(got.imu.end(), b.imu.begin(), b.imu.end());
    got.mag.insert(got.mag.end(), b.mag.begin(), b.mag.end());
  });
  source.start();
  got.decoder = source.decoderCounters();
  if (format_after)
    *format_after = source.streamFormat();
  return got;
}

void expectRawSamples(const Collected& got, int n, double rate_hz, const std::string& what) {
  ASSERT_EQ(got.imu.size(), static_cast<std::size_t>(n)) << what;
  ASSERT_EQ(got.mag.size(), static_cast<std::size_t>(n)) << what;
  for (int k = 0; k < n; ++k) {
    const double t = k / rate_hz;
    const ImuSample want = wire::rawToImu(countsOf(k), t);
    const MagSample want_mag = wire::rawToMag(countsOf(k), t);
    ASSERT_DOUBLE_EQ(got.imu[k].t_s, t) << what << " line " << k;
    ASSERT_EQ(got.imu[k].acc_body_m_s2, want.acc_body_m_s2) << what << " line " << k;
    ASSERT_EQ(got.imu[k].gyro_body_rad_s, want.gyro_body_rad_s) << what << " line " << k;
    ASSERT_EQ(got.mag[k].mag_sensor_uT, want_mag.mag_sensor_uT) << what << " line " << k;
    ASSERT_DOUBLE_EQ(got.mag[k].t_s, t) << what << " line " << k;
  }
}

TEST(TextStreamSource, RawLinesAnyEndingAnyChunkingAutoDetected) {
  wire::StreamDecoderParams params;  // auto
  params.raw.sample_rate_hz = 250.0;
  const int n = 400;
  for (const std::string ending : {"\n", "\r\n", "\r"}) {
    const QByteArray data = QByteArray::fromStdString(rawText(n, ending));
    for (qint64 chunk : {qint64{1}, qint64{7}, qint64{64}, qint64{4096}, qint64{65536}}) {
      wire::StreamFormat format = wire::StreamFormat::Auto;
      const Collected got = viaBuffer(data, chunk, params, &format);
      const std::string what = "ending " + std::to_string(ending.size()) + "/" +
                               std::to_string(static_cast<int>(ending[0])) + " chunk " +
                               std::to_string(chunk);
      EXPECT_EQ(format, wire::StreamFormat::RawText) << what;
      expectRawSamples(got, n, 250.0, what);
      EXPECT_EQ(got.decoder.frames, static_cast<std::uint64_t>(n)) << what;
      EXPECT_EQ(got.decoder.bad_lines, 0u) << what;
      EXPECT_EQ(got.decoder.garbage_bytes, 0u) << what;
      EXPECT_EQ(got.decoder.bytes, static_cast<std::uint64_t>(data.size())) << what;
    }
  }
}

TEST(TextStreamSource, RawTimeIsLineIndexOverTheNominalRateWhateverTheArrival) {
  // The default rate (100 Hz, Adafruit's sketches) and a forced format give the same times.
  wire::StreamDecoderParams params;
  params.format = wire::StreamFormat::RawText;
  const Collected got = viaBuffer(QByteArray::fromStdString(rawText(50, "\r\n")), 3, params);
  expectRawSamples(got, 50, 100.0, "forced raw, default rate");
}

TEST(TextStreamSource, CsvTextAutoDetectedAndChunkingInvariant) {
  const QByteArray data = QByteArray::fromStdString(csvText(300));
  const Collected whole = viaBuffer(data, 1 << 20, {});
  ASSERT_EQ(whole.imu.size(), 300u);
  ASSERT_EQ(whole.mag.size(), 75u);
  EXPECT_DOUBLE_EQ(whole.imu[10].t_s, 0.05);  // times from the t column
  EXPECT_NEAR(whole.imu[10].gyro_body_rad_s.x(), 0.01, 1e-12);
  EXPECT_NEAR(whole.mag[2].mag_sensor_uT.x(), 20.08, 1e-12);
  for (qint64 chunk : {qint64{1}, qint64{5}, qint64{333}}) {
    wire::StreamFormat format = wire::StreamFormat::Auto;
    const Collected got = viaBuffer(data, chunk, {}, &format);
    EXPECT_EQ(format, wire::StreamFormat::Csv) << chunk;
    ASSERT_EQ(got.imu.size(), whole.imu.size()) << chunk;
    ASSERT_EQ(got.mag.size(), whole.mag.size()) << chunk;
    for (std::size_t i = 0; i < got.imu.size(); ++i) {
      ASSERT_EQ(got.imu[i].t_s, whole.imu[i].t_s);
      ASSERT_EQ(got.imu[i].acc_body_m_s2, whole.imu[i].acc_body_m_s2);
    }
  }
}

TEST(TextStreamSource, BinaryFramesStillDetectedAndForcedFormatsAreObeyed) {
  std::vector<std::uint8_t> frames;
  for (int k = 0; k < 20; ++k) {
    adis16470::Burst b;
    b.data_cntr = static_cast<std::uint16_t>(k);
    b.accel[2] = 800;
    wire::appendImuFrame(frames, static_cast<std::uint32_t>(1000 * k), b);
  }
  const QByteArray binary(reinterpret_cast<const char*>(frames.data()),
                          static_cast<qsizetype>(frames.size()));
  const QByteArray raw = QByteArray::fromStdString(rawText(20, "\n"));
  wire::StreamFormat format = wire::StreamFormat::Auto;
  EXPECT_EQ(viaBuffer(binary, 9, {}, &format).imu.size(), 20u);
  EXPECT_EQ(format, wire::StreamFormat::Binary);

  wire::StreamDecoderParams forced;
  forced.format = wire::StreamFormat::Binary;
  const Collected raw_as_binary = viaBuffer(raw, 64, forced, &format);
  EXPECT_EQ(format, wire::StreamFormat::Binary);
  EXPECT_TRUE(raw_as_binary.imu.empty());
  EXPECT_EQ(raw_as_binary.decoder.garbage_bytes, static_cast<std::uint64_t>(raw.size()));

  forced.format = wire::StreamFormat::Csv;
  const Collected raw_as_csv = viaBuffer(raw, 64, forced, &format);
  EXPECT_EQ(format, wire::StreamFormat::Csv);
  EXPECT_TRUE(raw_as_csv.imu.empty());
  EXPECT_GT(raw_as_csv.decoder.garbage_bytes, 0u);

  forced.format = wire::StreamFormat::RawText;
  const Collected binary_as_raw = viaBuffer(binary, 64, forced, &format);
  EXPECT_EQ(format, wire::StreamFormat::RawText);
  EXPECT_TRUE(binary_as_raw.imu.empty());
}

TEST(TextStreamSource, GarbageIsCountedNotCrashedOn) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  QByteArray noise;
  for (int i = 0; i < 20000; ++i)
    noise.append(static_cast<char>(byte(rng)));
  // Noise alone: nothing decoded, every byte accounted for as garbage or still pending.
  wire::StreamFormat format = wire::StreamFormat::Auto;
  const Collected only_noise = viaBuffer(noise, 100, {}, &format);
  EXPECT_TRUE(only_noise.imu.empty());
  EXPECT_GT(only_noise.decoder.garbage_bytes, 10000u);

  // Raw: text with bad lines (malformed numbers, truncated, binary junk) between good ones.
  std::string text = "boot: MotionCal sketch v1\r\n";  // an ignored line
  const std::string good = rawText(30, "\n");
  const std::size_t half = good.find('\n', good.size() / 2) + 1;  // at a line end
  text += good.substr(0, half);
  text += "Raw:1,2,x,4,5,6,7,8,9\nRaw:1,2,3\n";
  text += std::string("\x01\xff\x7f junk\n", 9);
  text += good.substr(half);
  const Collected mixed = viaBuffer(QByteArray::fromStdString(text), 13, {}, &format);
  EXPECT_EQ(format, wire::StreamFormat::RawText);
  EXPECT_EQ(mixed.imu.size(), 30u);
  EXPECT_EQ(mixed.decoder.bad_lines, 2u);
  EXPECT_GE(mixed.decoder.ignored_lines, 2u);
  EXPECT_GT(mixed.decoder.garbage_bytes, 0u);
}

TEST(TextStreamSource, RawAndCsvTextOverARealPseudoTerminal) {
  coreApp();
  struct Case {
    const char* name;
    wire::StreamFormat format;  ///< asked for
    wire::StreamFormat expected;
    std::string text;
    std::size_t imu;
  };
  const std::vector<Case> cases = {
      {"raw, mixed line ends, auto", wire::StreamFormat::Auto, wire::StreamFormat::RawText,
       rawTextMixedEndings(300), 300},
      {"raw \\r\\n, forced", wire::StreamFormat::RawText, wire::StreamFormat::RawText,
       rawText(300, "\r\n"), 300},
      {"csv, auto", wire::StreamFormat::Auto, wire::StreamFormat::Csv, csvText(300), 300},
  };
  for (const Case& c : cases) {
    test::Pty pty;
    ASSERT_TRUE(pty.open());
    SerialSettings settings;
    settings.port = pty.slave_path;
    SerialSource source(settings);
    source.setStreamFormat(c.format);
    Collected got;
    QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
      got.imu.insert(got.imu.end(), b.imu.begin(), b.imu.end());
      got.mag.insert(got.mag.end(), b.mag.begin(), b.mag.end());
    });
    source.start();
    ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Connected; }, 3000))
        << c.name << ": " << source.stateReason().toStdString();
    // Irregular writes (1..200 bytes), so lines straddle the reads.
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::size_t> len(1, 200);
    for (std::size_t at = 0; at < c.text.size();) {
      const std::size_t n = std::min(len(rng), c.text.size() - at);
      ASSERT_TRUE(pty.write(QByteArray::fromStdString(c.text.substr(at, n)))) << c.name;
      at += n;
      if (at % 7 == 0)
        test::spinFor(1);
    }
    EXPECT_TRUE(spinUntil([&] { return got.imu.size() >= c.imu; }, 5000))
        << c.name << ": got " << got.imu.size();
    EXPECT_EQ(got.imu.size(), c.imu) << c.name;
    EXPECT_EQ(source.streamFormat(), c.expected) << c.name;
    if (c.text[0] == 'R')
      expectRawSamples(got, static_cast<int>(c.imu), 100.0, c.name);
    source.stop();
  }
}

}  // namespace
