#include "io/replay/replay_source.hpp"

#include <QFileInfo>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace sins::io {

namespace {
// As fast as possible still yields to the event loop every this many bytes.
constexpr qint64 kFastBatchBytes = 256 * 1024;
}  // namespace

ReplaySource::ReplaySource(ReplaySettings settings, QObject* parent)
    : DataSource(parent), settings_(std::move(settings)) {}

ReplaySource::~ReplaySource() = default;

QString ReplaySource::description() const {
  return QStringLiteral("replay %1").arg(QFileInfo(settings_.path).fileName());
}

double ReplaySource::durationS() const {
  if (is_session_)
    return static_cast<double>(session_.durationNs()) * 1e-9;
  return 0.0;
}

double ReplaySource::positionS() const {
  return static_cast<double>(playheadNs()) * 1e-9;
}

bool ReplaySource::load(QString* error) {
  next_ = 0;
  raw_chunks_.clear();
  if (session_.open(settings_.path)) {
    is_session_ = true;
    header_ = session_.header();
    count_ = session_.chunks().size();
    return true;
  }
  // Not a session: replay the file's bytes untimed, in fixed chunks (the decoder detects the
  // format). A session with a bad header is reported, not replayed as garbage.
  const QString session_error = session_.error();
  if (!session_error.contains(QStringLiteral("bad magic"))) {
    *error = session_error;
    return false;
  }
  is_session_ = false;
  header_ = SessionHeader{};
  raw_.setFileName(settings_.path);
  if (!raw_.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("cannot open %1: %2").arg(settings_.path, raw_.errorString());
    return false;
  }
  const qint64 step = std::max<qint64>(1, settings_.raw_chunk_bytes);
  for (qint64 off = 0; off < raw_.size(); off += step)
    raw_chunks_.push_back({0, off, std::min(step, raw_.size() - off)});
  count_ = raw_chunks_.size();
  return true;
}

void ReplaySource::start() {
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &ReplaySource::onTick);
  }
  QString error;
  if (!load(&error)) {
    setState(SourceState::Error, error);
    return;
  }
  base_ns_ = 0;
  wall_.start();
  playing_ = true;
  setState(SourceState::Replaying, description());
  timer_->start(settings_.speed > 0 ? 5 : 0);
}

void ReplaySource::stop() {
  playing_ = false;
  if (timer_)
    timer_->stop();
  setState(SourceState::Disconnected, QStringLiteral("stopped"));
}

void ReplaySource::pause() {
  if (!playing_)
    return;
  base_ns_ = playheadNs();
  playing_ = false;
  timer_->stop();
  setState(SourceState::Paused, QStringLiteral("paused at %1 s").arg(positionS(), 0, 'f', 3));
}

void ReplaySource::resume() {
  if (playing_ || !timer_ || state() == SourceState::Finished || state() == SourceState::Error)
    return;
  playing_ = true;
  wall_.restart();
  setState(SourceState::Replaying, description());
  timer_->start(settings_.speed > 0 ? 5 : 0);
}

void ReplaySource::seek(double position_s) {
  if (!timer_)
    return;
  const double clamped = std::clamp(position_s, 0.0, durationS());
  base_ns_ = static_cast<std::int64_t>(std::llround(clamped * 1e9));
  wall_.restart();
  next_ = is_session_ ? session_.chunkAtOrAfter(base_ns_) : 0;
  emit positionChanged(clamped, durationS());
  if (state() == SourceState::Finished) {
    playing_ = true;
    setState(SourceState::Replaying, description());
    timer_->start(settings_.speed > 0 ? 5 : 0);
  }
}

void ReplaySource::setSpeed(double speed) {
  base_ns_ = playheadNs();
  wall_.restart();
  settings_.speed = std::max(0.0, speed);
  if (playing_ && timer_)
    timer_->start(settings_.speed > 0 ? 5 : 0);
}

std::int64_t ReplaySource::playheadNs() const {
  if (!playing_ || settings_.speed <= 0) {
    if (settings_.speed <= 0 && is_session_ && next_ > 0 && next_ <= count_)
      return session_.chunks()[next_ - 1].host_time_ns;
    return base_ns_;
  }
  return base_ns_ +
         static_cast<std::int64_t>(static_cast<double>(wall_.nsecsElapsed()) * settings_.speed);
}

bool ReplaySource::deliverChunk(std::size_t i) {
  if (is_session_) {
    const auto payload = session_.readChunk(i);
    if (!payload) {
      playing_ = false;
      timer_->stop();
      setState(SourceState::Error, session_.error());
      return false;
    }
    deliverBytes(*payload);
    return true;
  }
  const Chunk& c = raw_chunks_[i];
  raw_.seek(c.offset);
  deliverBytes(raw_.read(c.size));
  return true;
}

void ReplaySource::onTick() {
  if (!playing_)
    return;
  if (settings_.speed <= 0) {
    qint64 sent = 0;
    while (next_ < count_ && sent < kFastBatchBytes) {
      const qint64 size =
          is_session_ ? session_.chunks()[next_].payload_size : raw_chunks_[next_].size;
      if (!deliverChunk(next_))
        return;
      ++next_;
      sent += size;
    }
  } else {
    const std::int64_t now = playheadNs();
    while (is_session_ && next_ < count_ && session_.chunks()[next_].host_time_ns <= now) {
      if (!deliverChunk(next_))
        return;
      ++next_;
    }
    if (!is_session_) {
      // Untimed raw file at a finite speed: one chunk per tick.
      if (next_ < count_ && !deliverChunk(next_++))
        return;
    }
  }
  emit positionChanged(positionS(), durationS());
  if (next_ >= count_) {
    playing_ = false;
    timer_->stop();
    setState(SourceState::Finished, QStringLiteral("end of %1 (%2 chunks)")
                                        .arg(QFileInfo(settings_.path).fileName())
                                        .arg(count_));
  }
}

}  // namespace sins::io
