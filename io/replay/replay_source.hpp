#pragma once
// Plays a session file (or any raw byte-stream file: `Raw:` text, CSV, binary wire capture)
// through the DataSource interface, so everything downstream sees what it saw live.
// Real time (speed 1), ×N (speed N), as fast as possible (speed 0); pause, resume, seek.
#include <QElapsedTimer>
#include <QFile>

#include <memory>

#include "io/record/session_reader.hpp"
#include "io/source/data_source.hpp"

class QTimer;

namespace sins::io {

struct ReplaySettings {
  QString path;
  double speed = 1.0;  ///< 1 = real time, N = N times faster, 0 = as fast as possible
  /// For files that are not sessions (no timing): bytes per delivered chunk.
  qint64 raw_chunk_bytes = 4096;
};

class ReplaySource : public DataSource {
  Q_OBJECT
 public:
  explicit ReplaySource(ReplaySettings settings, QObject* parent = nullptr);
  ~ReplaySource() override;

  QString description() const override;
  /// Header of the session being played (defaults for raw files).
  const SessionHeader& header() const { return header_; }
  bool isSession() const { return is_session_; }
  double durationS() const;
  double positionS() const;

 public slots:
  void start() override;
  void stop() override;
  void pause();
  void resume();
  /// Jumps to `position_s` (clamped to the file); playing continues from the first chunk there.
  void seek(double position_s);
  void setSpeed(double speed);

 signals:
  void positionChanged(double position_s, double duration_s);

 private:
  struct Chunk {
    std::int64_t t_ns;
    qint64 offset;
    qint64 size;
  };
  bool load(QString* error);
  void onTick();
  std::int64_t playheadNs() const;
  bool deliverChunk(std::size_t i);

  ReplaySettings settings_;
  SessionHeader header_;
  SessionReader session_;
  QFile raw_;
  bool is_session_ = false;
  std::vector<Chunk> raw_chunks_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  QTimer* timer_ = nullptr;
  QElapsedTimer wall_;
  std::int64_t base_ns_ = 0;  ///< file time when wall_ was (re)started
  bool playing_ = false;
};

}  // namespace sins::io
