// libFuzzer target: the Raw: and CSV text decoders and the auto-detecting stream decoder. The
// first byte picks the chunk size; every decoder sees the same stream.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/wire/csv_text_decoder.hpp"
#include "io/wire/raw_text_decoder.hpp"
#include "io/wire/stream_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

template <class Decoder>
void run(Decoder& decoder, const std::uint8_t* data, std::size_t size, std::size_t chunk) {
  std::vector<sins::wire::Event> events;
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = size - at < chunk ? size - at : chunk;
    decoder.feed(data + at, n, events);
  }
  const auto tally = sins::fuzz::checkEvents(events);
  const sins::wire::DecoderCounters c = decoder.counters();
  sins::fuzz::checkCounters(c, size, tally);
  SINS_FUZZ_CHECK(c.bad_lines <= c.lines);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const std::size_t chunk = 1 + data[0] % 128;
  ++data;
  --size;

  sins::wire::RawTextDecoder raw;
  run(raw, data, size, chunk);
  SINS_FUZZ_CHECK(raw.pendingBytes() <= size);

  sins::wire::CsvTextDecoder csv;
  run(csv, data, size, chunk);

  sins::wire::StreamDecoder detecting;
  run(detecting, data, size, chunk);

  // Detection on a buffer never reads outside it and returns a known format.
  const sins::wire::StreamFormat f = sins::wire::detectFormat(data, size);
  SINS_FUZZ_CHECK(sins::wire::toString(f) != nullptr);
  return 0;
}
