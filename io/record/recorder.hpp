#pragma once
// Records a DataSource's byte stream into a session file: connect bytesReceived to append().
// The bytes go to a temporary file next to the target (io::OutputFile), flushed every
// `flush_period` (≤ 1 s), so a killed app leaves "<path>.partial-XXXXXX" readable up to its last
// flush; stop() syncs it and renames it over the target. A write error (disk full, file size
// limit) stops the recording with recordingFailed(): acquisition is not affected, no partial file
// is left and a previous file at the target is unchanged (the one output rule, docs/headless.md).
#include <QElapsedTimer>
#include <QObject>

#include <chrono>

#include "io/record/session_writer.hpp"

class QTimer;

namespace sins::io {

class Recorder : public QObject {
  Q_OBJECT
 public:
  explicit Recorder(QObject* parent = nullptr,
                    std::chrono::milliseconds flush_period = std::chrono::milliseconds(500));
  ~Recorder() override;

  /// Starts a new session file. False with error() on failure.
  bool start(const QString& path, const SessionHeader& header);
  bool isRecording() const { return recording_; }
  const QString& error() const { return writer_.error(); }
  std::int64_t bytesWritten() const { return writer_.bytesWritten(); }
  std::int64_t chunksRecorded() const { return chunks_; }
  /// Where the bytes are while recording (renamed to the target by stop()).
  QString temporaryPath() const { return writer_.temporaryPath(); }

 public slots:
  void append(const QByteArray& chunk);
  /// Flushes, syncs and renames the file into place; returns false if the recording had failed.
  bool stop();
  bool flush();
  /// Stops without saving: the temporary file is removed, a previous file at the target stays.
  void discard();

 signals:
  void recordingFailed(const QString& error);

 private:
  void fail();

  SessionWriter writer_;
  QTimer* flush_timer_ = nullptr;
  QElapsedTimer clock_;
  bool recording_ = false;
  std::int64_t chunks_ = 0;
};

}  // namespace sins::io
