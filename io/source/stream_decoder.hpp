#pragma once
// Turns a received byte stream into SampleBatch contents with the plain C++ decoders of io/wire.
// One instance per stream: it keeps the partial frame, the timestamp unwrapping and DATA_CNTR
// tracking between chunks.
#include <QByteArray>

#include <vector>

#include "io/wire/binary_decoder.hpp"

namespace sins::io {

struct SampleBatch;

class StreamDecoder {
 public:
  /// Appends what `chunk` completes to `batch` (samples, device info, replies) and sets
  /// batch.decoder to the counters after it.
  void decode(const QByteArray& chunk, SampleBatch& batch);
  const wire::DecoderCounters& counters() const { return binary_.counters(); }
  void reset() { binary_.reset(); }

 private:
  wire::BinaryDecoder binary_;
  std::vector<wire::Event> events_;  // reused between chunks
};

}  // namespace sins::io
