#include "io/device/calibration_upload.hpp"

#include <QTimer>

#include <cstring>

namespace sins::io {

namespace {

QString statusName(std::uint8_t status) {
  switch (status) {
    case SINS_WIRE_STATUS_OK:
      return QStringLiteral("OK");
    case SINS_WIRE_STATUS_BAD_ARGUMENT:
      return QStringLiteral("bad argument");
    case SINS_WIRE_STATUS_UNSUPPORTED:
      return QStringLiteral("unsupported");
    case SINS_WIRE_STATUS_BUSY:
      return QStringLiteral("busy");
    case SINS_WIRE_STATUS_STORAGE_ERROR:
      return QStringLiteral("storage error");
    case SINS_WIRE_STATUS_DEVICE_ERROR:
      return QStringLiteral("device error");
    default:
      return QStringLiteral("status %1").arg(status);
  }
}

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

sins_wire_calibration_t toWireCalibration(const calib::MagCalibration& calibration) {
  sins_wire_calibration_t w{};
  for (int k = 0; k < 3; ++k)
    w.hard_iron_uT[k] = static_cast<float>(calibration.hard_iron_uT[k]);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      w.soft_iron[3 * r + k] = static_cast<float>(calibration.soft_iron_W(r, k));
  return w;
}

QString compareCalibrations(const sins_wire_calibration_t& sent,
                            const sins_wire_calibration_t& read) {
  for (int i = 0; i < 3; ++i) {
    if (!sameBits(sent.hard_iron_uT[i], read.hard_iron_uT[i]))
      return QStringLiteral("hard_iron_uT[%1]: sent %2, read %3")
          .arg(i)
          .arg(sent.hard_iron_uT[i], 0, 'g', 9)
          .arg(read.hard_iron_uT[i], 0, 'g', 9);
  }
  for (int i = 0; i < 9; ++i) {
    if (!sameBits(sent.soft_iron[i], read.soft_iron[i]))
      return QStringLiteral("soft_iron[%1]: sent %2, read %3")
          .arg(i)
          .arg(sent.soft_iron[i], 0, 'g', 9)
          .arg(read.soft_iron[i], 0, 'g', 9);
  }
  return QString();
}

CalibrationUploader::CalibrationUploader(DataSource* source, CalibrationUploadSettings settings,
                                         QObject* parent)
    : QObject(parent), source_(source), settings_(settings) {
  qRegisterMetaType<sins::io::CalibrationUploadResult>("sins::io::CalibrationUploadResult");
  timer_ = new QTimer(this);
  timer_->setSingleShot(true);
  connect(timer_, &QTimer::timeout, this, &CalibrationUploader::onTimeout);
  if (source_)
    connect(source_, &DataSource::samplesDecoded, this, &CalibrationUploader::onBatch);
}

bool CalibrationUploader::upload(const sins_wire_calibration_t& calibration) {
  if (busy() || !source_)
    return false;
  wanted_ = calibration;
  result_ = CalibrationUploadResult{};
  seq_ = next_seq_++;
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  const std::size_t n = sins_wire_encode_upload_calibration(buf, sizeof buf, seq_, &wanted_);
  frame_ = QByteArray(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
  phase_ = Phase::WaitAck;
  sendCurrent();
  return phase_ != Phase::Idle;
}

void CalibrationUploader::sendCurrent() {
  int& attempts = phase_ == Phase::WaitAck ? result_.upload_attempts : result_.read_attempts;
  ++attempts;
  if (!source_->sendToDevice(frame_)) {
    finish(false, QStringLiteral("the source cannot send to the device (%1)")
                      .arg(sourceStateName(source_->state())));
    return;
  }
  timer_->start(settings_.reply_timeout_ms);
}

void CalibrationUploader::startReadBack() {
  seq_ = next_seq_++;
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  const std::size_t n = sins_wire_encode_read_calibration(buf, sizeof buf, seq_);
  frame_ = QByteArray(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
  phase_ = Phase::WaitReadBack;
  sendCurrent();
}

void CalibrationUploader::onBatch(const SampleBatch& batch) {
  if (phase_ == Phase::WaitAck) {
    for (const auto& a : batch.acks) {
      if (a.ack.seq != seq_ || a.ack.cmd_type != SINS_WIRE_TYPE_UPLOAD_CALIBRATION)
        continue;
      timer_->stop();
      if (a.ack.status != SINS_WIRE_STATUS_OK) {
        finish(
            false,
            QStringLiteral("the device refused the calibration: %1").arg(statusName(a.ack.status)));
        return;
      }
      startReadBack();
      return;
    }
  } else if (phase_ == Phase::WaitReadBack) {
    for (const auto& c : batch.calibrations) {
      if (c.request_seq != seq_)
        continue;
      timer_->stop();
      result_.read_back = c.calibration;
      if (c.status != SINS_WIRE_CAL_VALID) {
        finish(false, QStringLiteral("the device reports no stored calibration after the upload"));
        return;
      }
      const QString diff = compareCalibrations(wanted_, c.calibration);
      finish(diff.isEmpty(),
             diff.isEmpty() ? QString() : QStringLiteral("read-back differs: ") + diff);
      return;
    }
  }
}

void CalibrationUploader::onTimeout() {
  if (phase_ == Phase::Idle)
    return;
  const int attempts = phase_ == Phase::WaitAck ? result_.upload_attempts : result_.read_attempts;
  if (attempts >= settings_.attempts) {
    finish(false, phase_ == Phase::WaitAck
                      ? QStringLiteral("no ACK for UPLOAD_CALIBRATION after %1 attempts of %2 ms")
                            .arg(attempts)
                            .arg(settings_.reply_timeout_ms)
                      : QStringLiteral("no CALIBRATION reply after %1 attempts of %2 ms")
                            .arg(attempts)
                            .arg(settings_.reply_timeout_ms));
    return;
  }
  sendCurrent();  // same frame, same sequence number: a device that got it twice just re-ACKs
}

void CalibrationUploader::finish(bool ok, const QString& error) {
  timer_->stop();
  phase_ = Phase::Idle;
  result_.ok = ok;
  result_.error = error;
  emit finished(result_);
}

}  // namespace sins::io
