#include <gtest/gtest.h>

#include <string>

#include "io/wire/csv_text_decoder.hpp"
#include "io/wire/raw_text_decoder.hpp"
#include "io/wire/stream_decoder.hpp"
#include "wire/wire_test_stream.hpp"

namespace sins::wire {
namespace {

const std::uint8_t* bytes(const std::string& s) {
  return reinterpret_cast<const std::uint8_t*>(s.data());
}

template <class Decoder>
std::vector<Event> feedBytewise(Decoder& d, const std::string& s) {
  std::vector<Event> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    d.feed(bytes(s) + i, 1, out);
  return out;
}

template <class Decoder>
std::vector<Event> feedWhole(Decoder& d, const std::string& s) {
  std::vector<Event> out;
  d.feed(bytes(s), s.size(), out);
  return out;
}

TEST(RawText, ConvertsCountsWithTheSketchScaleFactors) {
  RawTextDecoder d;
  const auto ev = feedWhole(d, "Raw:0,0,8192,16,0,-16,100,-200,305\n");
  ASSERT_EQ(ev.size(), 2u);
  const auto& imu = std::get<ImuEvent>(ev[0]);
  EXPECT_FALSE(imu.has_burst);
  EXPECT_DOUBLE_EQ(imu.sample.acc_body_m_s2.z(), kStandardGravity_m_s2);
  EXPECT_DOUBLE_EQ(imu.sample.gyro_body_rad_s.x(), kDegToRad);
  EXPECT_DOUBLE_EQ(imu.sample.gyro_body_rad_s.z(), -kDegToRad);
  const auto& mag = std::get<MagEvent>(ev[1]);
  EXPECT_NEAR(mag.sample.mag_sensor_uT.x(), 10.0, 1e-12);
  EXPECT_NEAR(mag.sample.mag_sensor_uT.y(), -20.0, 1e-12);
  EXPECT_NEAR(mag.sample.mag_sensor_uT.z(), 30.5, 1e-12);
}

TEST(RawText, AllLineEndingsAndChunkingsGiveTheSameSamples) {
  const std::string lines[] = {"Raw:1,2,3,4,5,6,7,8,9", "Raw:-1,-2,-3,-4,-5,-6,-7,-8,-9",
                               "Raw: 10, 20, 30, 40, 50, 60, 70, 80, 90"};
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    std::string text;
    for (const auto& l : lines)
      text += l + eol;
    RawTextDecoder a, b;
    const auto whole = feedWhole(a, text);
    const auto bytewise = feedBytewise(b, text);
    ASSERT_EQ(whole.size(), 6u) << "eol " << static_cast<int>(eol[0]);
    ASSERT_EQ(bytewise.size(), 6u);
    for (std::size_t i = 0; i < whole.size(); i += 2) {
      EXPECT_EQ(std::get<ImuEvent>(whole[i]).sample.acc_body_m_s2,
                std::get<ImuEvent>(bytewise[i]).sample.acc_body_m_s2);
      EXPECT_EQ(std::get<MagEvent>(whole[i + 1]).sample.mag_sensor_uT,
                std::get<MagEvent>(bytewise[i + 1]).sample.mag_sensor_uT);
    }
    EXPECT_NEAR(std::get<MagEvent>(whole[5]).sample.mag_sensor_uT.z(), 9.0, 1e-12);
    EXPECT_DOUBLE_EQ(std::get<ImuEvent>(whole[4]).sample.t_s, 2.0 / 100.0);  // nominal 100 Hz
    EXPECT_EQ(a.counters().bad_lines, 0u);
  }
}

TEST(RawText, CountsGarbageAndPartialLinesWithoutCrashing) {
  std::string text =
      "Raw:1,2,3\n"                                 // too few fields
      "Uni:0.1,0.2,0.3,0,0,0,1,2,3\n"               // another line type: ignored
      "Raw:1,2,3,4,5,6,7,8,9,10\n"                  // too many
      "Raw:1,2,x,4,5,6,7,8,9\n"                     // not a number
      "Raw:99999999999,2,3,4,5,6,7,8,9\n"           // out of range
      + std::string(3000, 'z') + "\n"               // overlong
      + std::string("\x00\xff\xa5\x5a", 4) + "\n"   // binary junk
      + "Raw:1,2,3,4,5,6,7,8,9\n" + "Raw:1,2,3,4";  // partial line, still pending
  RawTextDecoder d;
  const auto ev = feedBytewise(d, text);
  EXPECT_EQ(ev.size(), 2u);
  const auto& c = d.counters();
  EXPECT_EQ(c.bad_lines, 4u);
  EXPECT_EQ(c.ignored_lines, 2u);  // Uni: and the junk line
  EXPECT_EQ(c.overlong_lines, 1u);
  EXPECT_EQ(c.frames, 1u);
  EXPECT_EQ(d.pendingBytes(), 11u);
  EXPECT_EQ(c.bytes, text.size());
}

TEST(CsvText, ProjectCsvRowsEmptyMagnetometerMeansNoSample) {
  const std::string text =
      "t,gx,gy,gz,ax,ay,az,mx,my,mz\n"
      "0.000,0.1,0.2,0.3,0,0,9.8,20,0,-40\n"
      "0.005,0.1,0.2,0.3,0,0,9.8,,,\n"
      "0.010,0.1,0.2,0.3,0,0,9.8,21,1,-41\n"
      "0.015,0.1,0.2,0.3,0,0,9.8,21,,\n";  // incomplete magnetometer: bad row
  CsvTextDecoder d;
  const auto ev = feedBytewise(d, text);
  int imu = 0, mag = 0;
  for (const auto& e : ev) {
    imu += std::holds_alternative<ImuEvent>(e);
    mag += std::holds_alternative<MagEvent>(e);
  }
  EXPECT_EQ(imu, 3);
  EXPECT_EQ(mag, 2);
  EXPECT_EQ(d.counters().bad_lines, 1u);
  EXPECT_DOUBLE_EQ(std::get<ImuEvent>(ev[0]).sample.gyro_body_rad_s.z(), 0.3);  // SI by default
  EXPECT_DOUBLE_EQ(std::get<MagEvent>(ev.back()).sample.t_s, 0.010);
}

TEST(CsvText, FusionHeaderUnitsAndSampleAndHoldMagnetometer) {
  const std::string text =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
      "Accelerometer Y (g),Accelerometer Z (g),Magnetometer X (uT),Magnetometer Y (uT),"
      "Magnetometer Z (uT)\r\n"
      "0,90,0,0,0,0,1,15,0.5,-41\r\n"
      "0.01,90,0,0,0,0,1,15,0.5,-41\r\n"
      "0.02,90,0,0,0,0,1,16,0.5,-41\r\n";
  CsvTextDecoder d;
  const auto ev = feedWhole(d, text);
  ASSERT_EQ(ev.size(), 5u);  // 3 IMU, 2 new magnetometer values
  EXPECT_NEAR(std::get<ImuEvent>(ev[0]).sample.gyro_body_rad_s.x(), kPi / 2, 1e-12);
  EXPECT_NEAR(std::get<ImuEvent>(ev[0]).sample.acc_body_m_s2.z(), kStandardGravity_m_s2, 1e-12);
  EXPECT_TRUE(d.schema()->fusion_style);
  CsvTextDecoder keep_all(CsvTextDecoderParams{.units = {}, .mag_hold = MagHoldMode::Off});
  EXPECT_EQ(feedWhole(keep_all, text).size(), 6u);
}

TEST(StreamDecoder, DetectsBinaryAfterTextNoise) {
  const auto frames = test::makeFrames(100, false, 1, false);
  const auto frame_bytes = test::concat(frames);
  std::string text = "boot v1.2\r\n";
  text.append(reinterpret_cast<const char*>(frame_bytes.data()), frame_bytes.size());
  StreamDecoder d;
  const auto ev = feedBytewise(d, text);
  EXPECT_EQ(d.format(), StreamFormat::Binary);
  EXPECT_EQ(ev.size(), frames.size());
  EXPECT_EQ(d.counters().garbage_bytes, 11u);
}

TEST(StreamDecoder, DetectsRawTextAndCsvAndCanBeForced) {
  const std::string raw = "hello\nRaw:1,2,3,4,5,6,7,8,9\nRaw:1,2,3,4,5,6,7,8,9\n";
  StreamDecoder a;
  EXPECT_EQ(feedWhole(a, raw).size(), 4u);
  EXPECT_EQ(a.format(), StreamFormat::RawText);

  const std::string csv = "t,mx,my,mz\n0,1,2,3\n0.1,1,2,4\n";
  StreamDecoder b;
  EXPECT_EQ(feedBytewise(b, csv).size(), 2u);
  EXPECT_EQ(b.format(), StreamFormat::Csv);

  StreamDecoderParams binary_only;
  binary_only.format = StreamFormat::Binary;
  StreamDecoder forced(binary_only);
  EXPECT_TRUE(feedWhole(forced, raw).empty());
  EXPECT_EQ(forced.counters().garbage_bytes, raw.size());
}

TEST(StreamDecoder, UndecidableInputStaysBounded) {
  std::string junk(100000, 'q');
  StreamDecoder d;
  EXPECT_TRUE(feedWhole(d, junk).empty());
  EXPECT_EQ(d.format(), StreamFormat::Auto);
  EXPECT_EQ(d.counters().bytes, junk.size());
  EXPECT_GE(d.counters().garbage_bytes, junk.size() - 4096);
}

}  // namespace
}  // namespace sins::wire
