#include "io/record/recorder.hpp"

#include <QTimer>

namespace sins::io {

Recorder::Recorder(QObject* parent, std::chrono::milliseconds flush_period) : QObject(parent) {
  flush_timer_ = new QTimer(this);
  flush_timer_->setInterval(flush_period);
  connect(flush_timer_, &QTimer::timeout, this, &Recorder::flush);
}

Recorder::~Recorder() {
  stop();
}

bool Recorder::start(const QString& path, const SessionHeader& header) {
  stop();
  chunks_ = 0;
  if (!writer_.open(path, header))
    return false;
  recording_ = true;
  clock_.start();
  flush_timer_->start();
  return true;
}

void Recorder::append(const QByteArray& chunk) {
  if (!recording_)
    return;
  writer_.append(clock_.nsecsElapsed(), chunk);
  ++chunks_;
  // Large bursts (replay as fast as possible) are written out early to bound memory.
  if (writer_.pendingBytes() > (1 << 20) && !writer_.flush())
    fail();
}

bool Recorder::flush() {
  if (!recording_)
    return !writer_.failed();
  if (!writer_.flush()) {
    fail();
    return false;
  }
  return true;
}

bool Recorder::stop() {
  if (!recording_)
    return !writer_.failed();
  flush_timer_->stop();
  recording_ = false;
  const bool ok = writer_.close();
  if (!ok)
    emit recordingFailed(writer_.error());
  return ok;
}

void Recorder::discard() {
  flush_timer_->stop();
  recording_ = false;
  writer_.discard();
}

void Recorder::fail() {
  recording_ = false;
  flush_timer_->stop();
  writer_.close();
  emit recordingFailed(writer_.error());
}

}  // namespace sins::io
