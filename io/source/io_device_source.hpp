#pragma once
// A source reading any open QIODevice (QBuffer, QFile, QProcess, a socket): the same delivery path
// the serial source uses, so tests can drive it from a QBuffer.
#include <QPointer>

#include "io/source/data_source.hpp"

class QIODevice;

namespace sins::io {

class IoDeviceSource : public DataSource {
  Q_OBJECT
 public:
  /// `device` is not owned and must be open for reading. `max_chunk_bytes` caps one delivery.
  explicit IoDeviceSource(QIODevice* device, qint64 max_chunk_bytes = 64 * 1024,
                          QObject* parent = nullptr);

  QString description() const override;

 public slots:
  void start() override;
  void stop() override;
  bool sendToDevice(const QByteArray& bytes) override;

 private:
  void drain();

  QPointer<QIODevice> device_;
  qint64 max_chunk_bytes_;
  bool running_ = false;
};

}  // namespace sins::io
