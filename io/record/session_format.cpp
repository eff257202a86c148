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
