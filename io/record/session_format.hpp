#pragma once
// Session file (.sinsrec): the raw byte stream exactly as it arrived, for exact replay, plus a
// small header. All integers little endian.
//
//   header:  "SINSREC\0" (8 bytes) | u16 format version (1) | u16 reserved (0)
//            | u32 N | N bytes UTF-8 JSON (SessionHeader) | u32 CRC-32 of the JSON
//   chunk*:  i64 host time in ns since the session start | u32 L | L payload bytes
//            | u32 CRC-32 over the 12 header bytes and the payload
//
// A file cut anywhere (killed app, full disk) stays readable up to its last whole chunk.
#include <QJsonObject>
#include <QString>

#include <cstdint>

#include "io/wire/sins_wire.h"

namespace sins::io {

inline constexpr char kSessionMagic[8] = {'S', 'I', 'N', 'S', 'R', 'E', 'C', '\0'};
inline constexpr std::uint16_t kSessionFormatVersion = 1;
inline constexpr std::uint32_t kSessionMaxHeaderJsonBytes = 1u << 20;
inline constexpr std::uint32_t kSessionMaxChunkBytes = 16u << 20;
inline constexpr int kSessionChunkOverheadBytes = 8 + 4 + 4;

/// Stream formats a session can hold (the decoder to replay it with).
inline constexpr const char* kStreamFormatSinsWire = "sins-wire-v1";
inline constexpr const char* kStreamFormatRawText = "raw-text";  ///< MotionCal `Raw:` lines
inline constexpr const char* kStreamFormatCsvText = "csv-text";
inline constexpr const char* kStreamFormatAuto = "auto";  ///< detect on replay

struct SessionHeader {
  int format_version = kSessionFormatVersion;
  QString app_name;            ///< "SINS Studio"
  QString app_version;         ///< sins::kVersion of the recording app
  QString start_time_iso8601;  ///< UTC, e.g. "2026-12-13T03:45:12.345Z"
  QString stream_format = kStreamFormatAuto;
  QString source_description;  ///< "serial /dev/ttyUSB0 @ 921600"
  QJsonObject device_info;     ///< DEVICE_INFO fields when known, else empty

  QJsonObject toJson() const;
  static SessionHeader fromJson(const QJsonObject& json);
};

/// DEVICE_INFO as the JSON object kept in SessionHeader::device_info.
QJsonObject deviceInfoToJson(const sins_wire_device_info_t& info);

/// A header for a session starting now, filled with this app's name and version.
SessionHeader makeSessionHeader(const QString& stream_format, const QString& source_description);

}  // namespace sins::io
