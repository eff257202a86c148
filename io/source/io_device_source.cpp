#include "io/source/io_device_source.hpp"

#include <QIODevice>

#include <algorithm>

namespace sins::io {

IoDeviceSource::IoDeviceSource(QIODevice* device, qint64 max_chunk_bytes, QObject* parent)
    : DataSource(parent),
      device_(device),
      max_chunk_bytes_(max_chunk_bytes > 0 ? max_chunk_bytes : 1) {}

QString IoDeviceSource::description() const {
  return QStringLiteral("I/O device");
}

void IoDeviceSource::start() {
  if (!device_ || !device_->isReadable()) {
    setState(SourceState::Error, QStringLiteral("the device is not open for reading"));
    return;
  }
  running_ = true;
  connect(device_, &QIODevice::readyRead, this, &IoDeviceSource::drain, Qt::UniqueConnection);
  setState(SourceState::Connected, QString());
  drain();
}

void IoDeviceSource::stop() {
  running_ = false;
  if (device_)
    disconnect(device_, nullptr, this, nullptr);
  setState(SourceState::Disconnected, QStringLiteral("stopped"));
}

bool IoDeviceSource::sendToDevice(const QByteArray& bytes) {
  if (!running_ || !device_ || !device_->isWritable())
    return false;
  const qint64 n = device_->write(bytes);
  if (n > 0)
    mutableCounters().bytes_sent += static_cast<std::uint64_t>(n);
  return n == bytes.size();
}

void IoDeviceSource::drain() {
  if (!running_ || !device_)
    return;
  while (running_ && device_->bytesAvailable() > 0) {
    // What is there, at most the cap (read(n) allocates n bytes before it reads).
    const QByteArray chunk = device_->read(std::min(device_->bytesAvailable(), max_chunk_bytes_));
    if (chunk.isEmpty())
      break;
    deliverBytes(chunk);
  }
  // A random-access device (file, buffer) that is fully read is finished; a sequential one
  // (pipe, socket) waits for more.
  if (running_ && !device_->isSequential() && device_->atEnd())
    setState(SourceState::Finished, QStringLiteral("end of data"));
}

}  // namespace sins::io
