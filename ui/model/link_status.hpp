#pragma once
// Acquisition counters for the status bar, sent by the worker about once a second.
#include <QMetaType>
#include <QString>

namespace sins::ui {

enum class ConnectionState {
  kDisconnected,
  kConnecting,
  kConnected,
  kReconnecting,
  kStalled,    ///< connected but no sample for a while
  kReplaying,  ///< reading a session file; detail carries the position
  kError,
};

struct LinkStatus {
  double imu_rate_hz = 0.0;
  double mag_rate_hz = 0.0;
  long long lost_samples = 0;       ///< gaps in the device's data counter
  long long crc_errors = 0;         ///< frames dropped by the wire decoder
  double worker_cpu_percent = 0.0;  ///< CPU time of the worker thread / wall time
  bool recording = false;
  QString detail;  ///< free text, e.g. "replay 12.3 / 60.0 s"
};

const char* connectionStateText(ConnectionState state);

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::LinkStatus)
