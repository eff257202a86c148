#pragma once
// The device over a serial port (USB-UART or a pseudo-terminal), 8N1, no flow control.
// Reconnects by itself after an unplug (QSerialPort::ResourceError, or the device node vanishing):
// state `reconnecting`, retries with exponential backoff on the same path, back to `connected`.
// Reports `stalled` when no byte arrived for `stall_timeout`.
#include <QElapsedTimer>
#include <QList>
#include <QSerialPort>

#include <chrono>

#include "io/source/data_source.hpp"

class QTimer;

namespace sins::io {

/// Standard baud rates offered in the UI, up to 2 Mbaud (921,600 covers 2 kHz IMU + 430 Hz mag).
const QList<qint32>& standardBaudRates();

struct SerialSettings {
  QString port;                                            ///< "ttyUSB0" or a full path
  qint32 baud_rate = 921600;                               ///< bit/s
  std::chrono::milliseconds stall_timeout{2000};           ///< quiet time before `stalled`
  std::chrono::milliseconds reconnect_initial_delay{100};  ///< first retry after a loss
  std::chrono::milliseconds reconnect_max_delay{2000};     ///< backoff cap
  std::chrono::milliseconds watchdog_period{100};          ///< stall / vanished-device check
  qint64 read_chunk_bytes = 64 * 1024;                     ///< largest single delivery
};

class SerialSource : public DataSource {
  Q_OBJECT
 public:
  explicit SerialSource(SerialSettings settings, QObject* parent = nullptr);
  ~SerialSource() override;

  QString description() const override;
  const SerialSettings& settings() const { return settings_; }

 public slots:
  /// Opens the port (the QSerialPort is created here, in the thread that runs the source).
  void start() override;
  void stop() override;
  bool sendToDevice(const QByteArray& bytes) override;

 private:
  bool openPort(QString* error);
  void onReadyRead();
  void onError(QSerialPort::SerialPortError error);
  void onLinkLost(const QString& why);
  void retryOpen();
  void onWatchdog();
  QString systemPath() const;

  SerialSettings settings_;
  QSerialPort* port_ = nullptr;
  QTimer* watchdog_ = nullptr;
  QTimer* retry_timer_ = nullptr;
  QElapsedTimer since_last_byte_;
  std::chrono::milliseconds next_delay_{0};
  bool running_ = false;
};

}  // namespace sins::io
