#pragma once
// Where sins-sim's bytes go: a file (or stdout), or a pseudo-terminal that serial clients open.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace sins::simapp {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  /// Writes all bytes (a pty sink drops them while nobody reads; see PtySink). False on a hard
  /// error; error() says why.
  virtual bool write(const char* data, std::size_t size) = 0;
  virtual bool flush() { return true; }
  virtual std::string error() const { return {}; }
};

/// Hands a writer's buffered bytes to the sink and flushes it: the one flush step of every
/// sins-sim output writer. False with *error (the sink's reason) on a hard error.
inline bool writeAndFlush(ByteSink& sink, const char* data, std::size_t size, std::string* error) {
  if ((size > 0 && !sink.write(data, size)) || !sink.flush()) {
    *error = sink.error();
    return false;
  }
  return true;
}

/// File sink; path "-" means stdout.
std::unique_ptr<ByteSink> openFileSink(const std::string& path, std::string& error);

/// Pseudo-terminal sink: openpty() in raw mode; slavePath() is what clients open. The simulator
/// keeps its own slave descriptor open so the pty survives clients closing and reopening it;
/// while no client reads, data queued beyond 3 KiB is discarded (bytes are lost as on a real
/// serial line with nobody listening) and counted, so a reopening client gets fresh data.
class PtySink;
std::unique_ptr<PtySink> openPtySink(std::string& error);

class PtySink : public ByteSink {
 public:
  virtual std::string slavePath() const = 0;
  virtual std::uint64_t droppedBytes() const = 0;
  /// Bytes the client sent (commands), without waiting: 0 when there are none.
  virtual std::size_t readFromClient(std::uint8_t* buf, std::size_t cap) = 0;
};

}  // namespace sins::simapp
