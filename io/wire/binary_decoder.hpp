#pragma once
// Incremental decoder of SINS wire protocol v1 frames (sins_wire.h). Feed it the byte stream in
// any chunking; it emits the same events. A frame is accepted only with the right sync, version,
// length and CRC; after a bad candidate the search restarts at the byte after its sync, so a
// corrupted frame never hides the next good one. No allocation while decoding (the caller's
// event vector keeps its capacity when cleared).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/wire/data_counter_tracker.hpp"
#include "io/wire/events.hpp"
#include "io/wire/timestamp_unwrapper.hpp"

namespace sins::wire {

struct BinaryDecoderParams {
  /// Drop IMU samples that repeat the previous DATA_CNTR (they are counted either way).
  bool drop_duplicate_imu = true;
};

class BinaryDecoder {
 public:
  explicit BinaryDecoder(BinaryDecoderParams params = {});

  /// Decodes `n` bytes, appending events to `out` (never cleared here).
  void feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out);

  const DecoderCounters& counters() const { return counters_; }
  /// Bytes held back waiting for the rest of a frame.
  std::size_t pendingBytes() const { return used_; }
  void reset();

 private:
  std::size_t parse(const std::uint8_t* p, std::size_t n, std::vector<Event>& out);
  void accept(const std::uint8_t* frame, std::uint8_t type, std::size_t len,
              std::vector<Event>& out);
  void acceptImu(const std::uint8_t* payload, bool wide32, std::vector<Event>& out);
  void acceptMag(const std::uint8_t* payload, std::vector<Event>& out);
  void discard(std::size_t n);

  BinaryDecoderParams params_;
  DecoderCounters counters_;
  TimestampUnwrapper clock_;
  DataCounterTracker data_counter_;
  bool in_sync_ = true;  // a discard after a good frame (or at the start) counts as a resync
  std::vector<std::uint8_t> buf_;  // partial frame carried between feeds
  std::size_t used_ = 0;
};

}  // namespace sins::wire
