#pragma once
// Host side of the calibration upload: UPLOAD_CALIBRATION with a sequence number, wait for the
// ACK (timeout, retries with the same sequence number), then READ_CALIBRATION and compare the
// read-back bit for bit. Works with any DataSource that can send (serial, simulated device).
#include <QObject>
#include <QPointer>

#include "core/calib/mag_calibration.hpp"
#include "io/source/data_source.hpp"
#include "io/wire/sins_wire.h"

class QTimer;

namespace sins::io {

struct CalibrationUploadSettings {
  int reply_timeout_ms = 500;  ///< per attempt, waiting for the ACK / the CALIBRATION reply
  int attempts = 3;            ///< tries per command before giving up
};

struct CalibrationUploadResult {
  bool ok = false;
  QString error;  ///< empty when ok
  int upload_attempts = 0;
  int read_attempts = 0;
  sins_wire_calibration_t read_back{};  ///< what the device returned (valid when read)
};

class CalibrationUploader : public QObject {
  Q_OBJECT
 public:
  explicit CalibrationUploader(DataSource* source, CalibrationUploadSettings settings = {},
                               QObject* parent = nullptr);

  /// Starts an upload; finished() reports the outcome. False if one is already running or the
  /// source cannot send.
  bool upload(const sins_wire_calibration_t& calibration);
  bool busy() const { return phase_ != Phase::Idle; }

 signals:
  void finished(const sins::io::CalibrationUploadResult& result);

 private:
  enum class Phase { Idle, WaitAck, WaitReadBack };
  void onBatch(const SampleBatch& batch);
  void onTimeout();
  void sendCurrent();
  void startReadBack();
  void finish(bool ok, const QString& error);

  QPointer<DataSource> source_;
  CalibrationUploadSettings settings_;
  QTimer* timer_ = nullptr;
  Phase phase_ = Phase::Idle;
  std::uint16_t next_seq_ = 1;
  std::uint16_t seq_ = 0;
  QByteArray frame_;
  sins_wire_calibration_t wanted_{};
  CalibrationUploadResult result_;
};

/// The calibration as the wire's UPLOAD_CALIBRATION payload: W and b in the sensor's axes
/// (floats, W row-major); the board description stays on the host.
sins_wire_calibration_t toWireCalibration(const calib::MagCalibration& calibration);

/// "" when equal bit for bit, else the first differing field ("soft_iron[4]: sent 1.01, read 1").
QString compareCalibrations(const sins_wire_calibration_t& sent,
                            const sins_wire_calibration_t& read);

}  // namespace sins::io

Q_DECLARE_METATYPE(sins::io::CalibrationUploadResult)
