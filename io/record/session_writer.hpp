#pragma once
// Writes a session file (see session_format.hpp). Chunks are buffered in memory and written out
// by flush(); the caller flushes at least once a second (Recorder does). After the first write
// error the writer stops writing and keeps the error: the file holds everything before it.
#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>

#include "io/record/session_format.hpp"

namespace sins::io {

class SessionWriter {
 public:
  SessionWriter() = default;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;
  ~SessionWriter();

  /// Creates (truncates) `path` and writes the header. False with error() on failure.
  bool open(const QString& path, const SessionHeader& header);
  /// Queues one chunk received `host_time_ns` after the session start. False once failed.
  bool append(std::int64_t host_time_ns, const QByteArray& payload);
  /// Writes the queued chunks to the file. False (with error()) on a write error.
  bool flush();
  /// Flushes and closes.
  bool close();

  bool isOpen() const { return file_.isOpen(); }
  bool failed() const { return !error_.isEmpty(); }
  const QString& error() const { return error_; }
  std::int64_t bytesWritten() const { return bytes_written_; }
  std::int64_t chunksWritten() const { return chunks_written_; }
  std::int64_t pendingBytes() const { return pending_.size(); }

 private:
  bool writeAll(const QByteArray& bytes);

  QFile file_;
  QByteArray pending_;
  std::int64_t pending_chunks_ = 0;
  std::int64_t bytes_written_ = 0;
  std::int64_t chunks_written_ = 0;
  QString error_;
};

}  // namespace sins::io
