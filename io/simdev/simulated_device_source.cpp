#include "io/simdev/simulated_device_source.hpp"

#include <QTimer>

namespace sins::io {

SimulatedDeviceSource::SimulatedDeviceSource(SimulatedSourceSettings settings, QObject* parent)
    : DataSource(parent), settings_(std::move(settings)) {}

SimulatedDeviceSource::~SimulatedDeviceSource() = default;

QString SimulatedDeviceSource::description() const {
  return QStringLiteral("simulated device (%1, x%2)")
      .arg(QString::fromStdString(settings_.device.scenario.name))
      .arg(settings_.speed);
}

void SimulatedDeviceSource::start() {
  if (running_)
    return;
  device_ = std::make_unique<SimulatedDevice>(settings_.device);
  if (!device_->ok()) {
    setState(SourceState::Error, QString::fromStdString(device_->error()));
    return;
  }
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &SimulatedDeviceSource::onTick);
  }
  running_ = true;
  device_time_s_ = 0.0;
  wall_.start();
  setState(SourceState::Connected, description());
  // Firmware announces itself at boot.
  deliverBytes(device_->deviceInfoFrame(0));
  timer_->start(settings_.speed > 0 ? settings_.tick_ms : 0);
}

void SimulatedDeviceSource::stop() {
  running_ = false;
  if (timer_)
    timer_->stop();
  setState(SourceState::Disconnected, QStringLiteral("stopped"));
}

bool SimulatedDeviceSource::sendToDevice(const QByteArray& bytes) {
  if (!running_ || !device_)
    return false;
  mutableCounters().bytes_sent += static_cast<std::uint64_t>(bytes.size());
  QByteArray replies;
  device_->receiveFromHost(bytes, replies);
  if (!replies.isEmpty()) {
    QTimer::singleShot(0, this, [this, replies] {
      if (running_)
        deliverBytes(replies);
    });
  }
  return true;
}

void SimulatedDeviceSource::onTick() {
  if (!running_)
    return;
  device_time_s_ = settings_.speed > 0
                       ? static_cast<double>(wall_.nsecsElapsed()) * 1e-9 * settings_.speed
                       : device_time_s_ + settings_.fast_step_s;
  QByteArray frames;
  const bool more = device_->produceUntil(device_time_s_, frames);
  deliverBytes(frames);
  if (!more) {
    running_ = false;
    timer_->stop();
    if (device_->ok())
      setState(SourceState::Finished, QStringLiteral("the simulated scenario ended"));
    else
      setState(SourceState::Error, QString::fromStdString(device_->error()));
  }
}

}  // namespace sins::io
