#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "io/wire/crc_table.hpp"
#include "io/wire/sins_crc.h"

namespace {

const std::uint8_t* bytes(const char* s) {
  return reinterpret_cast<const std::uint8_t*>(s);
}

TEST(Crc32, StandardCheckValue) {
  EXPECT_EQ(sins_crc32(bytes("123456789"), 9), 0xCBF43926u);
  EXPECT_EQ(sins::wire::crc32(bytes("123456789"), 9), 0xCBF43926u);
  EXPECT_EQ(sins_crc32(bytes(""), 0), 0u);
}

TEST(Crc32, FirmwareAndHostImplementationsAgreeOnRandomChunks) {
  std::mt19937 rng(42);
  std::vector<std::uint8_t> data(4096);
  for (auto& b : data)
    b = static_cast<std::uint8_t>(rng());
  const std::uint32_t whole = sins_crc32(data.data(), data.size());
  EXPECT_EQ(sins::wire::crc32(data.data(), data.size()), whole);
  // Chunked update gives the same CRC as one pass.
  std::uint32_t crc = 0;
  std::size_t pos = 0;
  while (pos < data.size()) {
    const std::size_t n = std::min<std::size_t>(rng() % 97 + 1, data.size() - pos);
    crc = sins::wire::crc32Update(crc, data.data() + pos, n);
    pos += n;
  }
  EXPECT_EQ(crc, whole);
}

TEST(ByteOrder, LittleEndianRoundTrip) {
  std::uint8_t buf[4];
  sins_put_u32le(buf, 0x12345678u);
  EXPECT_EQ(buf[0], 0x78);
  EXPECT_EQ(buf[3], 0x12);
  EXPECT_EQ(sins_get_u32le(buf), 0x12345678u);
  sins_put_u16le(buf, 0xBEEFu);
  EXPECT_EQ(buf[0], 0xEF);
  EXPECT_EQ(sins_get_u16le(buf), 0xBEEFu);
}

}  // namespace
