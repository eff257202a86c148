#pragma once
// The connection tool bar: source (simulated device first, serial ports, file replay), scenario,
// baud, protocol, Connect/Disconnect, Record and a state indicator. It only asks; the worker
// reports back through setConnectionState().
#include <QWidget>

#include "ui/model/link_status.hpp"
#include "ui/panels/connection_request.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace sins::ui {

class ConnectionBar : public QWidget {
  Q_OBJECT
 public:
  explicit ConnectionBar(QWidget* parent = nullptr);

  /// Scenario names of the simulated device (the worker provides them from core/sim).
  void setScenarios(const QStringList& names);
  ConnectionRequest request() const;
  ConnectionState state() const { return state_; }

  QComboBox* sourceCombo() const { return source_; }
  QComboBox* scenarioCombo() const { return scenario_; }
  QComboBox* baudCombo() const { return baud_; }
  QPushButton* connectButton() const { return connect_; }
  QPushButton* recordButton() const { return record_; }
  QLabel* stateLabel() const { return state_label_; }

 public slots:
  void setConnectionState(sins::ui::ConnectionState state, const QString& detail = QString());
  void refreshPorts();

 signals:
  void connectRequested(const sins::ui::ConnectionRequest& request);
  void disconnectRequested();
  /// Start (with a file path) or stop (empty path) recording the session.
  void recordRequested(const QString& path);

 private:
  void onConnectClicked();
  void onRecordClicked();
  void onSourceChanged();
  void updateEnabled();

  QComboBox* source_ = nullptr;
  QComboBox* scenario_ = nullptr;
  QToolButton* refresh_ = nullptr;
  QToolButton* browse_ = nullptr;
  QComboBox* baud_ = nullptr;
  QComboBox* protocol_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* record_ = nullptr;
  QLabel* state_label_ = nullptr;
  QString replay_path_;
  ConnectionState state_ = ConnectionState::kDisconnected;
  bool recording_ = false;
};

}  // namespace sins::ui
