#include "io/wire/stream_decoder.hpp"

#include <string_view>

#include "io/wire/crc_table.hpp"
#include "io/wire/raw_text.hpp"

namespace sins::wire {

const char* toString(StreamFormat f) {
  switch (f) {
    case StreamFormat::Auto:
      return "auto";
    case StreamFormat::Binary:
      return "binary";
    case StreamFormat::RawText:
      return "raw-text";
    case StreamFormat::Csv:
      return "csv";
  }
  return "?";
}

bool streamFormatFromName(std::string_view name, StreamFormat* format) {
  if (name == "auto")
    *format = StreamFormat::Auto;
  else if (name == "binary")
    *format = StreamFormat::Binary;
  else if (name == "raw" || name == "raw-text")
    *format = StreamFormat::RawText;
  else if (name == "csv")
    *format = StreamFormat::Csv;
  else
    return false;
  return true;
}

namespace {

// Offset of the first complete frame with a good CRC, or n.
std::size_t firstFrame(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i + SINS_WIRE_OVERHEAD <= n; ++i) {
    if (p[i] != SINS_WIRE_SYNC0 || p[i + 1] != SINS_WIRE_SYNC1 || p[i + 2] != SINS_WIRE_VERSION)
      continue;
    const std::size_t len = sins_get_u16le(p + i + 4);
    const int expected = sins_wire_payload_length(p[i + 3]);
    if (len > SINS_WIRE_MAX_PAYLOAD || (expected >= 0 && len != static_cast<std::size_t>(expected)))
      continue;
    if (i + SINS_WIRE_OVERHEAD + len > n)
      continue;
    if (crc32(p + i, SINS_WIRE_HEADER_SIZE + len) ==
        sins_get_u32le(p + i + SINS_WIRE_HEADER_SIZE + len))
      return i;
  }
  return n;
}

}  // namespace

StreamFormat detectFormat(const std::uint8_t* data, std::size_t n) {
  const std::size_t frame_at = firstFrame(data, n);
  // Complete lines only: a partial line could still turn out to be anything.
  std::size_t start = 0;
  for (std::size_t i = 0; i < n && i < frame_at; ++i) {
    if (data[i] != '\n' && data[i] != '\r')
      continue;
    const std::string_view line(reinterpret_cast<const char*>(data) + start, i - start);
    start = i + 1;
    if (line.empty())
      continue;
    if (parseRawLine(line))
      return StreamFormat::RawText;
    if (parseCsvHeader(line).ok)
      return StreamFormat::Csv;
  }
  return frame_at < n ? StreamFormat::Binary : StreamFormat::Auto;
}

StreamDecoder::StreamDecoder(StreamDecoderParams params)
    : params_(params),
      format_(params.format),
      binary_(params.binary),
      raw_(params.raw),
      csv_(params.csv) {
  if (format_ == StreamFormat::Auto)
    pending_.reserve(params_.detect_window + SINS_WIRE_MAX_FRAME);
}

void StreamDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out) {
  if (format_ != StreamFormat::Auto) {
    feedActive(data, n, out);
    return;
  }
  // Detecting: look at the bytes in window-sized steps so the buffer stays bounded.
  while (n > 0 && format_ == StreamFormat::Auto) {
    const std::size_t take = std::min(n, params_.detect_window);
    pending_.insert(pending_.end(), data, data + take);
    data += take;
    n -= take;
    detect(out);
  }
  if (n > 0)
    feedActive(data, n, out);
}

void StreamDecoder::detect(std::vector<Event>& out) {
  const StreamFormat f = detectFormat(pending_.data(), pending_.size());
  if (f != StreamFormat::Auto) {
    format_ = f;
    feedActive(pending_.data(), pending_.size(), out);
    pending_.clear();
    pending_.shrink_to_fit();
    return;
  }
  if (pending_.size() >= params_.detect_window) {
    // Keep the newer half: a frame or line may be starting in it.
    const std::size_t drop = pending_.size() - params_.detect_window / 2;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(drop));
    detect_dropped_ += drop;
  }
}

void StreamDecoder::feedActive(const std::uint8_t* data, std::size_t n, std::vector<Event>& out) {
  switch (format_) {
    case StreamFormat::Binary:
      binary_.feed(data, n, out);
      break;
    case StreamFormat::RawText:
      raw_.feed(data, n, out);
      break;
    case StreamFormat::Csv:
      csv_.feed(data, n, out);
      break;
    case StreamFormat::Auto:
      break;
  }
}

DecoderCounters StreamDecoder::counters() const {
  DecoderCounters c;
  switch (format_) {
    case StreamFormat::Binary:
      c = binary_.counters();
      break;
    case StreamFormat::RawText:
      c = raw_.counters();
      break;
    case StreamFormat::Csv:
      c = csv_.counters();
      break;
    case StreamFormat::Auto:
      c.bytes = pending_.size();
      break;
  }
  c.bytes += detect_dropped_;
  c.garbage_bytes += detect_dropped_;
  if (detect_dropped_ > 0)
    ++c.resyncs;
  return c;
}

}  // namespace sins::wire
