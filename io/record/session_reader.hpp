#pragma once
// Reads a session file (see session_format.hpp): validates the header, indexes the chunks (for
// seeking) and tolerates a truncated last chunk (a killed app or a full disk).
#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

#include "io/record/session_format.hpp"

namespace sins::io {

struct SessionChunkInfo {
  std::int64_t host_time_ns = 0;  ///< since the session start
  qint64 payload_offset = 0;      ///< in the file
  std::uint32_t payload_size = 0;
};

class SessionReader {
 public:
  /// Opens and indexes `path`. False with error() when it is not a readable session file.
  bool open(const QString& path);

  const SessionHeader& header() const { return header_; }
  const std::vector<SessionChunkInfo>& chunks() const { return chunks_; }
  /// True when the file ends inside a chunk (the partial chunk is ignored).
  bool truncatedTail() const { return truncated_tail_; }
  /// Bytes after the last whole chunk (0 for a cleanly closed file).
  qint64 trailingBytes() const { return trailing_bytes_; }
  /// Time of the last chunk, ns.
  std::int64_t durationNs() const { return chunks_.empty() ? 0 : chunks_.back().host_time_ns; }
  const QString& error() const { return error_; }

  /// Payload of chunk `i`, CRC-checked; nullopt with error() when corrupt.
  std::optional<QByteArray> readChunk(std::size_t i);
  /// Index of the first chunk at or after `host_time_ns`.
  std::size_t chunkAtOrAfter(std::int64_t host_time_ns) const;

 private:
  QFile file_;
  SessionHeader header_;
  std::vector<SessionChunkInfo> chunks_;
  bool truncated_tail_ = false;
  qint64 trailing_bytes_ = 0;
  QString error_;
};

/// Reads a whole session's byte stream (concatenated chunks); nullopt with `error` when the file is
/// unreadable or corrupt.
std::optional<QByteArray> readSessionStream(const QString& path, QString* error,
                                            SessionHeader* header = nullptr);

}  // namespace sins::io
