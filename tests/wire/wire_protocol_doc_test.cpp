// docs/protocol.md cannot drift from the encoder: its example frames and its bandwidth table
// are recomputed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/wire/sins_wire.h"

namespace {

std::string readDoc() {
  // From the absolute source path CMake passes (<root>/tests/data), not __FILE__: the machine's
  // ccache (base_dir) makes __FILE__ relative, and ctest runs the tests in another directory.
  std::ifstream in(std::filesystem::path(SINS_TEST_DATA_DIR).parent_path().parent_path() /
                   "docs/protocol.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Bytes of the ```text block after "<!-- example NAME -->".
std::vector<std::uint8_t> docExample(const std::string& doc, const std::string& name) {
  const auto marker = doc.find("<!-- example " + name + " -->");
  if (marker == std::string::npos)
    return {};
  const auto start = doc.find("```text\n", marker);
  const auto end = doc.find("```", start + 8);
  std::istringstream hex(doc.substr(start + 8, end - start - 8));
  std::vector<std::uint8_t> bytes;
  std::string byte;
  while (hex >> byte)
    bytes.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return bytes;
}

std::string hexOf(const std::uint8_t* b, std::size_t n) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, i ? " %02X" : "%02X", b[i]);
    s += buf;
  }
  return s;
}

TEST(ProtocolDoc, ExampleFramesMatchTheEncoder) {
  const std::string doc = readDoc();
  ASSERT_FALSE(doc.empty()) << "docs/protocol.md not found";
  std::uint8_t b[SINS_WIRE_MAX_FRAME];

  sins_wire_imu_t s = {1000000u, 0, {10, -20, 300}, {0, 0, 800}, 50, 1234};
  std::size_t n = sins_wire_encode_imu16(b, sizeof b, &s);
  EXPECT_EQ(docExample(doc, "imu16"), std::vector<std::uint8_t>(b, b + n))
      << "encoder gives: " << hexOf(b, n);

  sins_wire_mag_t m = {1000250u, {1500, -750, -3000}, 200};
  n = sins_wire_encode_mag(b, sizeof b, &m);
  EXPECT_EQ(docExample(doc, "mag"), std::vector<std::uint8_t>(b, b + n))
      << "encoder gives: " << hexOf(b, n);

  sins_wire_ack_t a = {7, SINS_WIRE_TYPE_UPLOAD_CALIBRATION, SINS_WIRE_STATUS_OK, 0};
  n = sins_wire_encode_ack(b, sizeof b, &a);
  EXPECT_EQ(docExample(doc, "ack"), std::vector<std::uint8_t>(b, b + n))
      << "encoder gives: " << hexOf(b, n);

  EXPECT_NE(doc.find("0xCBF43926"), std::string::npos);
  EXPECT_EQ(sins_crc32(reinterpret_cast<const std::uint8_t*>("123456789"), 9), 0xCBF43926u);
}

std::string digits(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

TEST(ProtocolDoc, BandwidthTableIsRight) {
  const std::string doc = readDoc();
  const std::size_t frame16 = SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_IMU16;
  const std::size_t frame32 = SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_IMU32;
  const std::size_t frame_mag = SINS_WIRE_OVERHEAD + SINS_WIRE_LEN_MAG;
  const double kBauds[] = {9600,   19200,  38400,   57600,   115200, 230400,
                           460800, 921600, 1000000, 1500000, 2000000};
  // | IMU16 at 200 Hz [+ MAG 100 Hz] | bytes | bits | baud (load %) ...
  const std::regex row(
      R"(\| (?:(IMU16|IMU32) (?:at )?(\d+) Hz)?(?: \+ )?(?:MAG (?:at )?(\d+) Hz)? \| ([\d ]+) \| ([\d ]+) \| ([\d ]+) \((\d+) %\))");
  int rows = 0;
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it) {
    const auto& m = *it;
    double bytes = 0;
    if (m[1].matched)
      bytes += (m[1] == "IMU16" ? frame16 : frame32) * std::stod(m[2]);
    if (m[3].matched)
      bytes += frame_mag * std::stod(m[3]);
    SCOPED_TRACE(m.str());
    EXPECT_EQ(std::stod(digits(m[4])), bytes);
    EXPECT_EQ(std::stod(digits(m[5])), 10 * bytes);  // 8N1: 10 bits per byte
    double needed = 0;
    for (const double baud : kBauds) {
      if (10 * bytes <= 0.8 * baud) {
        needed = baud;
        break;
      }
    }
    EXPECT_EQ(std::stod(digits(m[6])), needed);
    EXPECT_EQ(std::stoi(m[7]), static_cast<int>(std::lround(100 * 10 * bytes / needed)));
    ++rows;
  }
  EXPECT_EQ(rows, 14);
}

}  // namespace
