// libFuzzer target: the binary wire-frame decoder. The first byte picks a chunk size, so the
// same stream is decoded whole and in chunks; both must give the same events and counters.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/wire/binary_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  ++data;
  --size;

  sins::wire::BinaryDecoder whole;
  std::vector<sins::wire::Event> whole_events;
  whole.feed(data, size, whole_events);
  const auto whole_tally = sins::fuzz::checkEvents(whole_events);
  const auto& c = whole.counters();
  sins::fuzz::checkCounters(c, size, whole_tally);
  // Every byte fed is in an accepted frame, in garbage, or still pending.
  SINS_FUZZ_CHECK(c.frame_bytes + c.garbage_bytes + whole.pendingBytes() == c.bytes);
  std::uint64_t by_type = 0;
  for (std::uint64_t n : c.frames_by_type)
    by_type += n;
  SINS_FUZZ_CHECK(by_type == c.frames);

  sins::wire::BinaryDecoder chunked;
  std::vector<sins::wire::Event> chunked_events;
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = size - at < chunk ? size - at : chunk;
    chunked.feed(data + at, n, chunked_events);
  }
  const auto chunked_tally = sins::fuzz::checkEvents(chunked_events);
  SINS_FUZZ_CHECK(chunked_tally.imu == whole_tally.imu);
  SINS_FUZZ_CHECK(chunked_tally.mag == whole_tally.mag);
  SINS_FUZZ_CHECK(chunked.counters().frames == c.frames);
  SINS_FUZZ_CHECK(chunked.counters().crc_errors == c.crc_errors);
  SINS_FUZZ_CHECK(chunked.pendingBytes() == whole.pendingBytes());
  return 0;
}
