#pragma once
// What the user asked to connect to, from the connection bar. The worker opens it.
#include <QMetaType>
#include <QString>

namespace sins::ui {

enum class SourceKind { kSimulatedDevice, kSerialPort, kReplayFile };

struct ConnectionRequest {
  SourceKind kind = SourceKind::kSimulatedDevice;
  QString scenario;                           ///< simulated device: scenario name
  QString port_path;                          ///< serial: e.g. "/dev/ttyUSB0"
  int baud = 921600;                          ///< serial
  QString protocol = QStringLiteral("auto");  ///< serial: auto (detect), binary, raw or csv
  QString replay_path;                        ///< replay: session file
};

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::ConnectionRequest)
