#pragma once
// Writes a session file (see session_format.hpp) through io::OutputFile. Chunks are buffered in
// memory and written out by flush(); the caller flushes at least once a second (Recorder does),
// so a killed app leaves the temporary file readable up to its last flush. close() syncs it and
// renames it over the target. After the first write error the writer stops and keeps the error;
// the temporary file is removed and a previous file at the target is unchanged.
#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>

#include "io/file/output_file.hpp"

#include "io/record/session_format.hpp"

namespace sins::io {

class SessionWriter {
 public:
  SessionWriter() = default;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;
  ~SessionWriter();

  /// Creates the temporary file for `path` and writes the header. False with error() on failure.
  bool open(const QString& path, const SessionHeader& header);
  /// Queues one chunk received `host_time_ns` after the session start. False once failed.
  bool append(std::int64_t host_time_ns, const QByteArray& payload);
  /// Writes the queued chunks to the file. False (with error()) on a write error.
  bool flush();
  /// Flushes, syncs and renames the file into place. False (with error()) if anything failed.
  bool close();
  /// Drops the file: the temporary file is removed, the target is unchanged.
  void discard() { file_.reset(); }

  bool isOpen() const { return file_ && !file_->failed() && !file_->committed(); }
  /// Where the bytes are until close() ("<path>.partial-XXXXXX"); empty when not recording.
  QString temporaryPath() const { return isOpen() ? file_->temporaryPath() : QString(); }
  bool failed() const { return !error_.isEmpty(); }
  const QString& error() const { return error_; }
  std::int64_t bytesWritten() const { return file_ ? file_->bytesWritten() : 0; }
  std::int64_t chunksWritten() const { return chunks_written_; }
  std::int64_t pendingBytes() const { return pending_.size(); }

 private:
  bool writeAll(const QByteArray& bytes);

  std::unique_ptr<OutputFile> file_;
  QByteArray pending_;
  std::int64_t pending_chunks_ = 0;
  std::int64_t chunks_written_ = 0;
  QString error_;
};

}  // namespace sins::io
