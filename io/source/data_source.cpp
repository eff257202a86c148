#include "io/source/data_source.hpp"

#include "io/source/stream_decoder.hpp"

namespace sins::io {

QString sourceStateName(SourceState state) {
  switch (state) {
    case SourceState::Disconnected:
      return QStringLiteral("disconnected");
    case SourceState::Connecting:
      return QStringLiteral("connecting");
    case SourceState::Connected:
      return QStringLiteral("connected");
    case SourceState::Reconnecting:
      return QStringLiteral("reconnecting");
    case SourceState::Stalled:
      return QStringLiteral("stalled");
    case SourceState::Replaying:
      return QStringLiteral("replaying");
    case SourceState::Paused:
      return QStringLiteral("paused");
    case SourceState::Finished:
      return QStringLiteral("finished");
    case SourceState::Error:
      return QStringLiteral("error");
  }
  return QStringLiteral("unknown");
}

void registerIoMetaTypes() {
  // qRegisterMetaType is itself idempotent and thread-safe.
  qRegisterMetaType<sins::io::SourceState>("sins::io::SourceState");
  qRegisterMetaType<sins::io::SourceCounters>("sins::io::SourceCounters");
  qRegisterMetaType<sins::io::SampleBatch>("sins::io::SampleBatch");
}

DataSource::DataSource(QObject* parent)
    : QObject(parent), decoder_(std::make_unique<StreamDecoder>()) {
  registerIoMetaTypes();
}

void DataSource::setDecoding(bool on) {
  if (on && !decoder_)
    decoder_ = std::make_unique<StreamDecoder>(decoder_params_);
  else if (!on)
    decoder_.reset();
}

void DataSource::setStreamDecoderParams(const wire::StreamDecoderParams& params) {
  decoder_params_ = params;
  if (decoder_)
    decoder_ = std::make_unique<StreamDecoder>(decoder_params_);
}

void DataSource::setStreamFormat(wire::StreamFormat format) {
  wire::StreamDecoderParams params = decoder_params_;
  params.format = format;
  setStreamDecoderParams(params);
}

wire::StreamFormat DataSource::streamFormat() const {
  return decoder_ ? decoder_->format() : wire::StreamFormat::Auto;
}

wire::DecoderCounters DataSource::decoderCounters() const {
  return decoder_ ? decoder_->counters() : wire::DecoderCounters{};
}

DataSource::~DataSource() = default;

bool DataSource::sendToDevice(const QByteArray& /*bytes*/) {
  return false;
}

void DataSource::setState(SourceState state, const QString& reason) {
  if (state == state_ && reason == reason_)
    return;
  state_ = state;
  reason_ = reason;
  emit stateChanged(state_, reason_);
}

void DataSource::deliverBytes(const QByteArray& chunk) {
  if (chunk.isEmpty())
    return;
  counters_.bytes_received += static_cast<std::uint64_t>(chunk.size());
  ++counters_.chunks_received;
  emit bytesReceived(chunk);
  if (decoder_) {
    SampleBatch batch;
    decoder_->decode(chunk, batch);
    if (!batch.empty()) {
      batch.counters = counters_;
      emit samplesDecoded(batch);
    }
  }
}

}  // namespace sins::io
