#include "io/record/session_reader.hpp"

#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <cstring>

#include "io/wire/crc_table.hpp"
#include "io/wire/sins_crc.h"

namespace sins::io {

namespace {
const std::uint8_t* bytes(const QByteArray& a) {
  return reinterpret_cast<const std::uint8_t*>(a.constData());
}
}  // namespace

bool SessionReader::open(const QString& path) {
  chunks_.clear();
  truncated_tail_ = false;
  trailing_bytes_ = 0;
  error_.clear();
  if (file_.isOpen())
    file_.close();
  file_.setFileName(path);
  if (!file_.open(QIODevice::ReadOnly)) {
    error_ = QStringLiteral("cannot open %1: %2").arg(path, file_.errorString());
    return false;
  }
  const QByteArray fixed = file_.read(16);
  if (fixed.size() < 16 ||
      std::memcmp(fixed.constData(), kSessionMagic, sizeof kSessionMagic) != 0) {
    error_ = QStringLiteral("%1 is not a SINS session file (bad magic)").arg(path);
    return false;
  }
  const std::uint16_t version = sins_get_u16le(bytes(fixed) + 8);
  if (version != kSessionFormatVersion) {
    error_ = QStringLiteral("%1: session format version %2 is not supported (this build reads %3)")
                 .arg(path)
                 .arg(version)
                 .arg(kSessionFormatVersion);
    return false;
  }
  const std::uint32_t json_size = sins_get_u32le(bytes(fixed) + 12);
  if (json_size > kSessionMaxHeaderJsonBytes) {
    error_ = QStringLiteral("%1: header length %2 is implausible").arg(path).arg(json_size);
    return false;
  }
  const QByteArray json = file_.read(json_size);
  const QByteArray crc_bytes = file_.read(4);
  if (json.size() != static_cast<qsizetype>(json_size) || crc_bytes.size() != 4) {
    error_ = QStringLiteral("%1: header is truncated").arg(path);
    return false;
  }
  if (sins::wire::crc32(bytes(json), json.size()) != sins_get_u32le(bytes(crc_bytes))) {
    error_ = QStringLiteral("%1: header CRC mismatch (corrupt file)").arg(path);
    return false;
  }
  QJsonParseError perr{};
  const QJsonDocument doc = QJsonDocument::fromJson(json, &perr);
  if (perr.error != QJsonParseError::NoError || !doc.isObject()) {
    error_ = QStringLiteral("%1: header is not valid JSON: %2").arg(path, perr.errorString());
    return false;
  }
  header_ = SessionHeader::fromJson(doc.object());

  // Index the chunks from their 12-byte headers; payloads are CRC-checked when read.
  const qint64 file_size = file_.size();
  qint64 pos = file_.pos();
  while (pos < file_size) {
    if (file_size - pos < 12) {
      truncated_tail_ = true;
      break;
    }
    file_.seek(pos);
    const QByteArray h = file_.read(12);
    SessionChunkInfo c;
    c.host_time_ns =
        static_cast<std::int64_t>(static_cast<std::uint64_t>(sins_get_u32le(bytes(h))) |
                                  (static_cast<std::uint64_t>(sins_get_u32le(bytes(h) + 4)) << 32));
    c.payload_size = sins_get_u32le(bytes(h) + 8);
    c.payload_offset = pos + 12;
    if (c.payload_size > kSessionMaxChunkBytes) {
      // A damaged length: everything before it is still good.
      truncated_tail_ = true;
      break;
    }
    if (file_size - c.payload_offset < static_cast<qint64>(c.payload_size) + 4) {
      truncated_tail_ = true;
      break;
    }
    chunks_.push_back(c);
    pos = c.payload_offset + c.payload_size + 4;
  }
  trailing_bytes_ = file_size - pos;
  return true;
}

std::optional<QByteArray> SessionReader::readChunk(std::size_t i) {
  if (i >= chunks_.size()) {
    error_ = QStringLiteral("chunk %1 does not exist").arg(i);
    return std::nullopt;
  }
  const SessionChunkInfo& c = chunks_[i];
  file_.seek(c.payload_offset - 12);
  const QByteArray all = file_.read(12 + static_cast<qint64>(c.payload_size) + 4);
  if (all.size() != 12 + static_cast<qsizetype>(c.payload_size) + 4) {
    error_ = QStringLiteral("chunk %1 could not be read").arg(i);
    return std::nullopt;
  }
  const std::uint32_t stored = sins_get_u32le(bytes(all) + 12 + c.payload_size);
  if (sins::wire::crc32(bytes(all), 12 + c.payload_size) != stored) {
    error_ = QStringLiteral("chunk %1 (file offset %2) fails its CRC: the file is corrupt there")
                 .arg(i)
                 .arg(c.payload_offset - 12);
    return std::nullopt;
  }
  return all.mid(12, c.payload_size);
}

std::size_t SessionReader::chunkAtOrAfter(std::int64_t host_time_ns) const {
  const auto it = std::lower_bound(
      chunks_.begin(), chunks_.end(), host_time_ns,
      [](const SessionChunkInfo& c, std::int64_t t) { return c.host_time_ns < t; });
  return static_cast<std::size_t>(it - chunks_.begin());
}

std::optional<QByteArray> readSessionStream(const QString& path, QString* error,
                                            SessionHeader* header) {
  SessionReader reader;
  if (!reader.open(path)) {
    if (error)
      *error = reader.error();
    return std::nullopt;
  }
  QByteArray stream;
  for (std::size_t i = 0; i < reader.chunks().size(); ++i) {
    const auto chunk = reader.readChunk(i);
    if (!chunk) {
      if (error)
        *error = reader.error();
      return std::nullopt;
    }
    stream.append(*chunk);
  }
  if (header)
    *header = reader.header();
  return stream;
}

}  // namespace sins::io
