#include "io/record/session_format.hpp"

#include <QDateTime>

#include "sins/version.hpp"

namespace sins::io {

QJsonObject SessionHeader::toJson() const {
  QJsonObject o;
  o[QStringLiteral("format_version")] = format_version;
  o[QStringLiteral("app_name")] = app_name;
  o[QStringLiteral("app_version")] = app_version;
  o[QStringLiteral("start_time")] = start_time_iso8601;
  o[QStringLiteral("stream_format")] = stream_format;
  o[QStringLiteral("source")] = source_description;
  o[QStringLiteral("device_info")] = device_info;
  return o;
}

SessionHeader SessionHeader::fromJson(const QJsonObject& o) {
  SessionHeader h;
  h.format_version = o.value(QStringLiteral("format_version")).toInt(0);
  h.app_name = o.value(QStringLiteral("app_name")).toString();
  h.app_version = o.value(QStringLiteral("app_version")).toString();
  h.start_time_iso8601 = o.value(QStringLiteral("start_time")).toString();
  h.stream_format = o.value(QStringLiteral("stream_format")).toString(kStreamFormatAuto);
  h.source_description = o.value(QStringLiteral("source")).toString();
  h.device_info = o.value(QStringLiteral("device_info")).toObject();
  return h;
}

QJsonObject deviceInfoToJson(const sins_wire_device_info_t& info) {
  QJsonObject o;
  o[QStringLiteral("firmware")] =
      QStringLiteral("%1.%2.%3").arg(info.fw_major).arg(info.fw_minor).arg(info.fw_patch);
  o[QStringLiteral("flags")] = info.flags;
  o[QStringLiteral("imu32")] = (info.flags & SINS_WIRE_INFO_FLAG_IMU32) != 0;
  o[QStringLiteral("imu_prod_id")] = info.imu_prod_id;
  o[QStringLiteral("mag_revid")] = info.mag_revid;
  o[QStringLiteral("device_serial")] = static_cast<qint64>(info.device_serial);
  o[QStringLiteral("imu_rate_hz")] = info.imu_rate_hz;
  o[QStringLiteral("mag_rate_hz")] = info.mag_rate_hz;
  o[QStringLiteral("gyro_range_deg_s")] = info.gyro_range_deg_s;
  o[QStringLiteral("accel_range_g")] = info.accel_range_g;
  o[QStringLiteral("gyro_lsb_per_deg_s")] = info.gyro_lsb_per_deg_s;
  o[QStringLiteral("accel_lsb_per_g")] = info.accel_lsb_per_g;
  o[QStringLiteral("mag_lsb_per_uT")] = info.mag_lsb_per_uT;
  o[QStringLiteral("mag_cycle_count")] = info.mag_cycle_count;
  o[QStringLiteral("imu_dec_rate")] = info.imu_dec_rate;
  return o;
}

SessionHeader makeSessionHeader(const QString& stream_format, const QString& source_description) {
  SessionHeader h;
  h.app_name = QString::fromUtf8(sins::kAppName);
  h.app_version = QString::fromUtf8(sins::kVersion);
  h.start_time_iso8601 = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
  h.stream_format = stream_format;
  h.source_description = source_description;
  return h;
}

}  // namespace sins::io
