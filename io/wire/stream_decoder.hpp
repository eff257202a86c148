#pragma once
// One decoder for whatever the device sends: binary frames, Raw: text or a CSV text stream,
// detected from the data (or forced). Same events and counters as the decoders it wraps.
#include <memory>
#include <string_view>
#include <vector>

#include "io/wire/binary_decoder.hpp"
#include "io/wire/csv_text_decoder.hpp"
#include "io/wire/raw_text_decoder.hpp"

namespace sins::wire {

enum class StreamFormat { Auto, Binary, RawText, Csv };

const char* toString(StreamFormat f);

/// "auto", "binary", "raw" (or "raw-text") and "csv", as the GUI's Protocol choice and the
/// headless --protocol option spell them. False (and *format untouched) for anything else.
bool streamFormatFromName(std::string_view name, StreamFormat* format);

struct StreamDecoderParams {
  StreamFormat format = StreamFormat::Auto;  ///< Auto: detect; anything else forces the format
  /// Auto: bytes kept while nothing is recognised; beyond that the oldest half is dropped
  /// (counted as garbage), so detection never holds more than this.
  std::size_t detect_window = 4096;
  BinaryDecoderParams binary;
  RawTextDecoderParams raw;
  CsvTextDecoderParams csv;
};

class StreamDecoder {
 public:
  explicit StreamDecoder(StreamDecoderParams params = {});
  void feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out);
  /// The format in use; Auto until detection has decided.
  StreamFormat format() const { return format_; }
  /// Counters of the decoder in use, plus bytes seen and dropped while detecting.
  DecoderCounters counters() const;

 private:
  void detect(std::vector<Event>& out);
  void feedActive(const std::uint8_t* data, std::size_t n, std::vector<Event>& out);

  StreamDecoderParams params_;
  StreamFormat format_;
  BinaryDecoder binary_;
  RawTextDecoder raw_;
  CsvTextDecoder csv_;
  std::vector<std::uint8_t> pending_;  // bytes seen while detecting
  std::uint64_t detect_dropped_ = 0;
};

/// Detection on a buffer: the format of the first recognisable thing in it (a binary frame with
/// a good CRC, a valid Raw: line, or a sensor CSV header line), or Auto if there is none.
StreamFormat detectFormat(const std::uint8_t* data, std::size_t n);

}  // namespace sins::wire
