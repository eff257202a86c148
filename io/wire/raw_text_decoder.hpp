#pragma once
// Incremental decoder of MotionCal / Adafruit "Raw:" lines into the same events as the binary
// decoder (no raw burst, no time stamps: time comes from the nominal line rate).
#include <vector>

#include "io/wire/events.hpp"
#include "io/wire/line_splitter.hpp"

namespace sins::wire {

struct RawTextDecoderParams {
  /// Lines per second the sketch sends, Hz; the k-th sample line gets t = k / rate. Raw: lines
  /// carry no time stamp (Adafruit's sketches loop at about 100 Hz).
  double sample_rate_hz = 100.0;
};

class RawTextDecoder {
 public:
  explicit RawTextDecoder(RawTextDecoderParams params = {}) : params_(params) {}
  void feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out);
  const DecoderCounters& counters() const { return counters_; }
  std::size_t pendingBytes() const { return lines_.pendingBytes(); }

 private:
  void onLine(std::string_view line, std::vector<Event>& out);

  RawTextDecoderParams params_;
  DecoderCounters counters_;
  LineSplitter lines_;
  std::uint64_t samples_ = 0;
};

}  // namespace sins::wire
