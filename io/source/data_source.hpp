#pragma once
// The one interface between a sample stream (serial port, simulated device, replayed file) and its
// consumers (the GUI worker, the headless `monitor`, the recorder). Every source delivers the raw
// byte stream in chunks (what the recorder keeps) and, when it decodes, SI samples in batches.
#include <QByteArray>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/types/samples.hpp"
#include "io/wire/events.hpp"
#include "io/wire/stream_decoder.hpp"

namespace sins::io {

class StreamDecoder;

/// Where a source is in its life. `Stalled` means "no bytes for a while": consumers must show a
/// gap, never zero motion.
enum class SourceState {
  Disconnected,  ///< not started, or stopped
  Connecting,    ///< first attempt to open
  Connected,     ///< bytes are flowing (or expected to)
  Reconnecting,  ///< the link was lost; retrying by itself
  Stalled,       ///< open, but no bytes for longer than the stall timeout
  Replaying,     ///< a file is playing (see ReplaySource::positionChanged)
  Paused,        ///< a replay is paused
  Finished,      ///< a replay reached the end of its file
  Error,         ///< gave up; the reason says why
};

/// "connected", "reconnecting", ... for logs and the status bar.
QString sourceStateName(SourceState state);

/// Source-level counters (decoder counters come from the decoder).
struct SourceCounters {
  std::uint64_t bytes_received = 0;
  std::uint64_t chunks_received = 0;
  std::uint64_t bytes_sent = 0;     ///< host -> device (commands)
  std::uint64_t reconnects = 0;     ///< successful re-opens after a loss
  std::uint64_t link_losses = 0;    ///< ResourceError / device vanished
  std::uint64_t stalls = 0;         ///< times the stream went quiet
  std::uint64_t open_failures = 0;  ///< failed open attempts
};

/// What one delivery decoded to, passed by value across threads: samples in SI units, the
/// device's replies, and the counters after this batch.
struct SampleBatch {
  std::vector<ImuSample> imu;
  std::vector<MagSample> mag;
  std::vector<sins_wire_device_info_t> device_info;  ///< DEVICE_INFO frames, in order
  std::vector<wire::AckEvent> acks;                  ///< ACK / NAK replies
  std::vector<wire::CalibrationEvent> calibrations;  ///< CALIBRATION replies
  SourceCounters counters;                           ///< the source's counters
  wire::DecoderCounters decoder;                     ///< the decoder's counters

  bool empty() const {
    return imu.empty() && mag.empty() && device_info.empty() && acks.empty() &&
           calibrations.empty();
  }
};

/// Registers the io value types for queued (cross-thread) signal connections. Idempotent.
void registerIoMetaTypes();

class DataSource : public QObject {
  Q_OBJECT
 public:
  explicit DataSource(QObject* parent = nullptr);
  ~DataSource() override;

  SourceState state() const { return state_; }
  /// Human-readable reason for the current state ("port /dev/ttyUSB0 vanished; retry in 400 ms").
  QString stateReason() const { return reason_; }
  const SourceCounters& counters() const { return counters_; }
  /// "serial /dev/ttyUSB0 @ 921600", "simulated device", "replay session.sinsrec".
  virtual QString description() const = 0;

  /// Decode the received bytes into samplesDecoded batches (on by default; the format is detected
  /// from the data: binary wire frames, Raw: text or CSV text). Off: bytes only (e.g. a
  /// recorder-only pipeline).
  void setDecoding(bool on);
  bool decoding() const { return decoder_ != nullptr; }
  /// Decoder settings: the stream format (Auto detects it; Binary, RawText or Csv force it) and
  /// the per-format options (e.g. the Raw: line rate that gives its samples their times). Takes
  /// effect from the next byte: the decoder starts afresh. Call before start().
  void setStreamDecoderParams(const wire::StreamDecoderParams& params);
  const wire::StreamDecoderParams& streamDecoderParams() const { return decoder_params_; }
  /// Shorthand for setStreamDecoderParams with only the format changed.
  void setStreamFormat(wire::StreamFormat format);
  /// The format the decoder uses: the forced one, the detected one, or Auto while detecting
  /// (and when decoding is off).
  wire::StreamFormat streamFormat() const;
  /// Counters of the decoder (all zero when decoding is off).
  wire::DecoderCounters decoderCounters() const;

 public slots:
  virtual void start() = 0;
  virtual void stop() = 0;
  /// Sends host-to-device bytes (commands). Returns false when the source cannot send.
  virtual bool sendToDevice(const QByteArray& bytes);

 signals:
  void stateChanged(sins::io::SourceState state, const QString& reason);
  /// The raw stream, in the chunks it arrived in.
  void bytesReceived(const QByteArray& chunk);
  /// Decoded samples, in batches (emitted by sources that decode).
  void samplesDecoded(const sins::io::SampleBatch& batch);

 protected:
  /// Changes state and emits stateChanged when the state or the reason changed.
  void setState(SourceState state, const QString& reason);
  /// Counts and emits one received chunk.
  void deliverBytes(const QByteArray& chunk);
  SourceCounters& mutableCounters() { return counters_; }

 private:
  SourceState state_ = SourceState::Disconnected;
  QString reason_;
  SourceCounters counters_;
  wire::StreamDecoderParams decoder_params_;
  std::unique_ptr<StreamDecoder> decoder_;
};

}  // namespace sins::io

Q_DECLARE_METATYPE(sins::io::SourceState)
Q_DECLARE_METATYPE(sins::io::SourceCounters)
Q_DECLARE_METATYPE(sins::io::SampleBatch)
