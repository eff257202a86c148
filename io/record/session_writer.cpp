#include "io/record/session_writer.hpp"

#include <QJsonDocument>

#include "io/wire/crc_table.hpp"
#include "io/wire/sins_crc.h"

namespace sins::io {

namespace {

void appendU16(QByteArray& out, std::uint16_t v) {
  std::uint8_t b[2];
  sins_put_u16le(b, v);
  out.append(reinterpret_cast<const char*>(b), 2);
}
void appendU32(QByteArray& out, std::uint32_t v) {
  std::uint8_t b[4];
  sins_put_u32le(b, v);
  out.append(reinterpret_cast<const char*>(b), 4);
}
void appendI64(QByteArray& out, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  appendU32(out, static_cast<std::uint32_t>(u & 0xFFFFFFFFu));
  appendU32(out, static_cast<std::uint32_t>(u >> 32));
}
std::uint32_t crcOf(const char* data, qsizetype n, std::uint32_t crc = 0) {
  return sins::wire::crc32Update(crc, reinterpret_cast<const std::uint8_t*>(data),
                                 static_cast<std::size_t>(n));
}

}  // namespace

SessionWriter::~SessionWriter() {
  close();
}

bool SessionWriter::open(const QString& path, const SessionHeader& header) {
  close();
  error_.clear();
  chunks_written_ = pending_chunks_ = 0;
  pending_.clear();
  file_ = std::make_unique<OutputFile>(path);
  if (!file_->open()) {
    error_ = QString::fromStdString(file_->error());
    return false;
  }
  const QByteArray json = QJsonDocument(header.toJson()).toJson(QJsonDocument::Compact);
  QByteArray head;
  head.append(kSessionMagic, sizeof kSessionMagic);
  appendU16(head, kSessionFormatVersion);
  appendU16(head, 0);
  appendU32(head, static_cast<std::uint32_t>(json.size()));
  head.append(json);
  appendU32(head, crcOf(json.constData(), json.size()));
  return writeAll(head);
}

bool SessionWriter::append(std::int64_t host_time_ns, const QByteArray& payload) {
  if (!isOpen())
    return false;
  const qsizetype start = pending_.size();
  appendI64(pending_, host_time_ns);
  appendU32(pending_, static_cast<std::uint32_t>(payload.size()));
  pending_.append(payload);
  appendU32(pending_, crcOf(pending_.constData() + start, pending_.size() - start));
  ++pending_chunks_;
  return true;
}

bool SessionWriter::flush() {
  if (!isOpen())
    return false;
  if (pending_.isEmpty())
    return true;
  const bool ok = writeAll(pending_);
  if (ok)
    chunks_written_ += pending_chunks_;
  pending_.clear();
  pending_chunks_ = 0;
  return ok;
}

bool SessionWriter::close() {
  if (!isOpen())
    return !failed();
  if (!flush())
    return false;
  if (!file_->commit()) {
    error_ = QString::fromStdString(file_->error());
    return false;
  }
  return true;
}

bool SessionWriter::writeAll(const QByteArray& bytes) {
  if (file_->write(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size()))) &&
      file_->flush())
    return true;
  error_ = QString::fromStdString(file_->error());
  return false;
}

}  // namespace sins::io
