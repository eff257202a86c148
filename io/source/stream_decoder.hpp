#pragma once
// Turns a received byte stream into SampleBatch contents with io/wire's StreamDecoder: binary wire
// frames, MotionCal/Adafruit Raw: text or a CSV text stream, detected from the data or forced.
// One instance per stream: it keeps the detection state, the partial frame or line, the
// timestamp unwrapping and DATA_CNTR tracking between chunks.
#include <QByteArray>

#include <vector>

#include "io/wire/stream_decoder.hpp"

namespace sins::io {

struct SampleBatch;

class StreamDecoder {
 public:
  explicit StreamDecoder(const wire::StreamDecoderParams& params = {})
      : params_(params), decoder_(params) {}
  /// Appends what `chunk` completes to `batch` (samples, device info, replies) and sets
  /// batch.decoder to the counters after it.
  void decode(const QByteArray& chunk, SampleBatch& batch);
  wire::DecoderCounters counters() const { return decoder_.counters(); }
  /// The format in use: the forced one, or Auto until detection has decided.
  wire::StreamFormat format() const { return decoder_.format(); }
  const wire::StreamDecoderParams& params() const { return params_; }
  /// Forgets everything (detection starts again when the format is Auto).
  void reset() { decoder_ = wire::StreamDecoder(params_); }

 private:
  wire::StreamDecoderParams params_;
  wire::StreamDecoder decoder_;
  std::vector<wire::Event> events_;  // reused between chunks
};

}  // namespace sins::io
