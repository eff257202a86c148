// The firmware's C receiver (sins_wire_rx.h) agrees with the host decoder, also on damaged data.
#include <gtest/gtest.h>

#include <random>

#include "io/wire/binary_decoder.hpp"
#include "io/wire/sins_wire_rx.h"
#include "wire/wire_test_stream.hpp"

namespace sins::wire {
namespace {

struct RxFrame {
  std::uint8_t type;
  std::vector<std::uint8_t> payload;
};

std::vector<RxFrame> receive(const std::vector<std::uint8_t>& bytes, sins_wire_rx_t& rx) {
  std::vector<RxFrame> out;
  sins_wire_rx_init(&rx);
  for (const std::uint8_t b : bytes) {
    if (!sins_wire_rx_push(&rx, b))
      continue;
    do {
      const std::uint8_t* p = sins_wire_rx_payload(&rx);
      out.push_back({sins_wire_rx_type(&rx), {p, p + sins_wire_rx_length(&rx)}});
    } while (sins_wire_rx_consume(&rx));
  }
  return out;
}

TEST(FirmwareRx, ReceivesEveryFrameOfACleanStream) {
  const auto frames = test::makeFrames(3000, false, 4);
  sins_wire_rx_t rx;
  const auto got = receive(test::concat(frames), rx);
  ASSERT_EQ(got.size(), frames.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].type, frames[i].type);
    ASSERT_TRUE(std::equal(got[i].payload.begin(), got[i].payload.end(),
                           frames[i].bytes.begin() + SINS_WIRE_HEADER_SIZE));
  }
  EXPECT_EQ(rx.dropped, 0u);
}

TEST(FirmwareRx, AgreesWithTheHostDecoderOnDamagedData) {
  auto bytes = test::concat(test::makeFrames(20000, true, 5));
  std::mt19937 rng(6);
  for (auto& b : bytes)
    if (rng() % 100 == 0)
      b ^= static_cast<std::uint8_t>(1 + rng() % 255);
  sins_wire_rx_t rx;
  const auto got = receive(bytes, rx);
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  const auto& c = decoder.counters();
  EXPECT_GT(c.crc_errors, 100u);
  EXPECT_EQ(got.size(), c.frames);
  EXPECT_EQ(rx.crc_errors, c.crc_errors);
  EXPECT_EQ(rx.bad_headers, c.bad_lengths + c.bad_versions);
  EXPECT_EQ(rx.dropped + rx.used, c.garbage_bytes + decoder.pendingBytes());
}

}  // namespace
}  // namespace sins::wire
