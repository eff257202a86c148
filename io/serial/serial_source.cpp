#include "io/serial/serial_source.hpp"

#include <QFileInfo>
#include <QSerialPortInfo>
#include <QTimer>

#include <algorithm>

namespace sins::io {

const QList<qint32>& standardBaudRates() {
  static const QList<qint32> rates = {9600,   19200,  38400,   57600,   115200, 230400,
                                      460800, 921600, 1000000, 1500000, 2000000};
  return rates;
}

SerialSource::SerialSource(SerialSettings settings, QObject* parent)
    : DataSource(parent), settings_(std::move(settings)) {}

SerialSource::~SerialSource() = default;

QString SerialSource::description() const {
  return QStringLiteral("serial %1 @ %2").arg(systemPath()).arg(settings_.baud_rate);
}

QString SerialSource::systemPath() const {
  return settings_.port.startsWith(QLatin1Char('/'))
             ? settings_.port
             : QSerialPortInfo(settings_.port).systemLocation();
}

void SerialSource::start() {
  if (running_)
    return;
  if (!port_) {
    port_ = new QSerialPort(this);
    connect(port_, &QSerialPort::readyRead, this, &SerialSource::onReadyRead);
    connect(port_, &QSerialPort::errorOccurred, this, &SerialSource::onError);
    watchdog_ = new QTimer(this);
    connect(watchdog_, &QTimer::timeout, this, &SerialSource::onWatchdog);
    retry_timer_ = new QTimer(this);
    retry_timer_->setSingleShot(true);
    connect(retry_timer_, &QTimer::timeout, this, &SerialSource::retryOpen);
  }
  running_ = true;
  setState(SourceState::Connecting, QStringLiteral("opening %1").arg(systemPath()));
  QString error;
  if (!openPort(&error)) {
    running_ = false;
    setState(SourceState::Error, error);
    return;
  }
  watchdog_->start(settings_.watchdog_period);
  setState(SourceState::Connected, QStringLiteral("%1 open").arg(systemPath()));
}

void SerialSource::stop() {
  running_ = false;
  if (retry_timer_)
    retry_timer_->stop();
  if (watchdog_)
    watchdog_->stop();
  if (port_ && port_->isOpen())
    port_->close();
  setState(SourceState::Disconnected, QStringLiteral("stopped"));
}

bool SerialSource::sendToDevice(const QByteArray& bytes) {
  if (!port_ || !port_->isOpen())
    return false;
  const qint64 n = port_->write(bytes);
  if (n > 0)
    mutableCounters().bytes_sent += static_cast<std::uint64_t>(n);
  return n == bytes.size();
}

bool SerialSource::openPort(QString* error) {
  port_->setPortName(settings_.port);
  if (!port_->open(QIODevice::ReadWrite)) {
    ++mutableCounters().open_failures;
    *error = QStringLiteral("cannot open %1: %2").arg(systemPath(), port_->errorString());
    port_->clearError();
    return false;
  }
  // Settings after open: QSerialPort applies them to the open descriptor.
  const bool ok =
      port_->setBaudRate(settings_.baud_rate) && port_->setDataBits(QSerialPort::Data8) &&
      port_->setParity(QSerialPort::NoParity) && port_->setStopBits(QSerialPort::OneStop) &&
      port_->setFlowControl(QSerialPort::NoFlowControl);
  if (!ok) {
    *error = QStringLiteral("cannot configure %1 (%2 8N1): %3")
                 .arg(systemPath())
                 .arg(settings_.baud_rate)
                 .arg(port_->errorString());
    port_->close();
    port_->clearError();
    ++mutableCounters().open_failures;
    return false;
  }
  since_last_byte_.start();
  next_delay_ = settings_.reconnect_initial_delay;
  return true;
}

void SerialSource::onReadyRead() {
  if (!running_)
    return;
  while (port_->bytesAvailable() > 0) {
    // Ask for what is there, not for the cap: read(n) allocates n bytes first. A 64 KiB buffer
    // per readyRead (a frame or two at 2 kHz) was mmap()ed and unmapped each time under ASan,
    // and the monitor fell behind a 2 kHz stream (docs/reliability.md, findings).
    const QByteArray chunk =
        port_->read(std::min(port_->bytesAvailable(), settings_.read_chunk_bytes));
    if (chunk.isEmpty())
      break;
    since_last_byte_.restart();
    if (state() == SourceState::Stalled)
      setState(SourceState::Connected, QStringLiteral("data resumed"));
    deliverBytes(chunk);
  }
}

void SerialSource::onError(QSerialPort::SerialPortError error) {
  if (!running_ || error == QSerialPort::NoError)
    return;
  // ResourceError is what an unplugged USB adapter (or a closed pty master) produces; a read
  // error on a port that is open means the same thing in practice.
  if (error == QSerialPort::ResourceError || error == QSerialPort::ReadError) {
    const QString why = QStringLiteral("%1: %2").arg(error == QSerialPort::ResourceError
                                                         ? QStringLiteral("ResourceError")
                                                         : QStringLiteral("ReadError"),
                                                     port_->errorString());
    // Closing the port inside its own error signal is unsafe; do it from the event loop.
    QTimer::singleShot(0, this, [this, why] { onLinkLost(why); });
  }
}

void SerialSource::onLinkLost(const QString& why) {
  if (!running_ || state() == SourceState::Reconnecting)
    return;
  ++mutableCounters().link_losses;
  if (port_->isOpen())
    port_->close();
  port_->clearError();
  next_delay_ = settings_.reconnect_initial_delay;
  setState(SourceState::Reconnecting, QStringLiteral("link to %1 lost (%2); retrying in %3 ms")
                                          .arg(systemPath(), why)
                                          .arg(next_delay_.count()));
  retry_timer_->start(next_delay_);
}

void SerialSource::retryOpen() {
  if (!running_)
    return;
  QString error;
  if (openPort(&error)) {
    ++mutableCounters().reconnects;
    setState(SourceState::Connected, QStringLiteral("%1 reopened").arg(systemPath()));
    return;
  }
  next_delay_ = std::min(next_delay_ * 2, settings_.reconnect_max_delay);
  setState(SourceState::Reconnecting,
           QStringLiteral("%1; retrying in %2 ms").arg(error).arg(next_delay_.count()));
  retry_timer_->start(next_delay_);
}

void SerialSource::onWatchdog() {
  if (!running_ || !port_->isOpen())
    return;
  // A vanished device node (USB unplug without an error from the driver yet).
  if (!QFileInfo::exists(systemPath())) {
    onLinkLost(QStringLiteral("device node vanished"));
    return;
  }
  if (state() == SourceState::Connected &&
      since_last_byte_.elapsed() > settings_.stall_timeout.count()) {
    ++mutableCounters().stalls;
    setState(SourceState::Stalled, QStringLiteral("no bytes from %1 for %2 s")
                                       .arg(systemPath())
                                       .arg(settings_.stall_timeout.count() / 1000.0, 0, 'f', 1));
  }
}

}  // namespace sins::io
