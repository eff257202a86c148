#include "ui/panels/connection_bar.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>

#include "io/serial/port_list.hpp"

namespace sins::ui {
namespace {

constexpr int kKindRole = Qt::UserRole;
constexpr int kPathRole = Qt::UserRole + 1;

QLabel* caption(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setStyleSheet(QStringLiteral("color:#555"));
  return label;
}

QString stateColour(ConnectionState state) {
  switch (state) {
    case ConnectionState::kConnected:
      return QStringLiteral("#2e7d32");
    case ConnectionState::kReplaying:
      return QStringLiteral("#1565c0");
    case ConnectionState::kConnecting:
    case ConnectionState::kReconnecting:
      return QStringLiteral("#f9a825");
    case ConnectionState::kStalled:
    case ConnectionState::kError:
      return QStringLiteral("#c62828");
    case ConnectionState::kDisconnected:
      break;
  }
  return QStringLiteral("#757575");
}

}  // namespace

ConnectionBar::ConnectionBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ConnectionBar"));
  source_ = new QComboBox(this);
  source_->setObjectName(QStringLiteral("sourceCombo"));
  source_->setMinimumContentsLength(26);
  source_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  scenario_ = new QComboBox(this);
  scenario_->setObjectName(QStringLiteral("scenarioCombo"));
  scenario_->setToolTip(tr("Motion the simulated device performs"));
  refresh_ = new QToolButton(this);
  refresh_->setText(tr("Refresh"));
  refresh_->setToolTip(tr("Look for serial ports again"));
  browse_ = new QToolButton(this);
  browse_->setText(tr("Open…"));
  browse_->setToolTip(tr("Choose a recorded session file to replay"));
  baud_ = new QComboBox(this);
  baud_->setObjectName(QStringLiteral("baudCombo"));
  for (int rate : {115200, 230400, 460800, 921600})
    baud_->addItem(QString::number(rate), rate);
  baud_->setCurrentIndex(baud_->count() - 1);
  baud_->setToolTip(tr("Serial baud rate [bit/s]"));
  protocol_ = new QComboBox(this);
  protocol_->addItem(tr("auto"), QStringLiteral("auto"));
  protocol_->addItem(tr("binary"), QStringLiteral("binary"));
  protocol_->addItem(tr("Raw: text"), QStringLiteral("raw"));
  protocol_->addItem(tr("CSV text"), QStringLiteral("csv"));
  protocol_->setToolTip(
      tr("Stream format; 'auto' detects binary frames, Raw: text or CSV text from the stream"));
  connect_ = new QPushButton(tr("Connect"), this);
  connect_->setObjectName(QStringLiteral("connectButton"));
  connect_->setDefault(true);
  record_ = new QPushButton(tr("● Record"), this);
  record_->setObjectName(QStringLiteral("recordButton"));
  record_->setCheckable(true);
  record_->setToolTip(tr("Record the raw session to a file"));
  state_label_ = new QLabel(this);
  state_label_->setObjectName(QStringLiteral("stateLabel"));
  state_label_->setMinimumWidth(200);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 3, 6, 3);
  layout->addWidget(caption(tr("Source"), this));
  layout->addWidget(source_);
  layout->addWidget(refresh_);
  layout->addWidget(browse_);
  layout->addWidget(caption(tr("Scenario"), this));
  layout->addWidget(scenario_);
  layout->addSpacing(8);
  layout->addWidget(caption(tr("Baud"), this));
  layout->addWidget(baud_);
  layout->addWidget(caption(tr("Protocol"), this));
  layout->addWidget(protocol_);
  layout->addSpacing(8);
  layout->addWidget(connect_);
  layout->addWidget(record_);
  layout->addSpacing(8);
  layout->addWidget(state_label_, 1);

  connect(source_, &QComboBox::currentIndexChanged, this, &ConnectionBar::onSourceChanged);
  connect(refresh_, &QToolButton::clicked, this, &ConnectionBar::refreshPorts);
  connect(browse_, &QToolButton::clicked, this, [this] {
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Replay a session"), settings.value(QStringLiteral("replay/folder")).toString(),
        tr("SINS sessions (*.sins *.bin);;All files (*)"));
    if (path.isEmpty())
      return;
    settings.setValue(QStringLiteral("replay/folder"), QFileInfo(path).absolutePath());
    replay_path_ = path;
    source_->setItemText(source_->count() - 1, tr("Replay: %1").arg(QFileInfo(path).fileName()));
    source_->setItemData(source_->count() - 1, path, kPathRole);
    source_->setCurrentIndex(source_->count() - 1);
  });
  connect(connect_, &QPushButton::clicked, this, &ConnectionBar::onConnectClicked);
  connect(record_, &QPushButton::clicked, this, &ConnectionBar::onRecordClicked);

  refreshPorts();
  setConnectionState(ConnectionState::kDisconnected);
}

void ConnectionBar::setScenarios(const QStringList& names) {
  const QString current = scenario_->currentText();
  scenario_->clear();
  scenario_->addItems(names);
  const int keep = scenario_->findText(current);
  if (keep >= 0)
    scenario_->setCurrentIndex(keep);
  updateEnabled();
}

void ConnectionBar::refreshPorts() {
  const QVariant current_path = source_->currentData(kPathRole);
  source_->blockSignals(true);
  source_->clear();
  source_->addItem(tr("Simulated device"), int(SourceKind::kSimulatedDevice));
  for (const auto& port : sins::io::availableSerialPorts()) {
    source_->addItem(port.displayText(), int(SourceKind::kSerialPort));
    source_->setItemData(source_->count() - 1, port.system_path, kPathRole);
  }
  source_->addItem(replay_path_.isEmpty()
                       ? tr("Replay a session file…")
                       : tr("Replay: %1").arg(QFileInfo(replay_path_).fileName()),
                   int(SourceKind::kReplayFile));
  source_->setItemData(source_->count() - 1, replay_path_, kPathRole);
  int index = 0;
  for (int i = 0; i < source_->count(); ++i)
    if (current_path.isValid() && source_->itemData(i, kPathRole) == current_path)
      index = i;
  source_->setCurrentIndex(index);
  source_->blockSignals(false);
  onSourceChanged();
}

ConnectionRequest ConnectionBar::request() const {
  ConnectionRequest r;
  r.kind = static_cast<SourceKind>(source_->currentData(kKindRole).toInt());
  r.scenario = scenario_->currentText();
  r.port_path =
      r.kind == SourceKind::kSerialPort ? source_->currentData(kPathRole).toString() : QString();
  r.baud = baud_->currentData().toInt();
  r.protocol = protocol_->currentData().toString();
  r.replay_path = r.kind == SourceKind::kReplayFile ? replay_path_ : QString();
  return r;
}

void ConnectionBar::onSourceChanged() {
  updateEnabled();
}

void ConnectionBar::updateEnabled() {
  const bool idle = state_ == ConnectionState::kDisconnected || state_ == ConnectionState::kError;
  const auto kind = static_cast<SourceKind>(source_->currentData(kKindRole).toInt());
  source_->setEnabled(idle);
  refresh_->setEnabled(idle);
  browse_->setEnabled(idle);
  scenario_->setEnabled(idle && kind == SourceKind::kSimulatedDevice && scenario_->count() > 0);
  baud_->setEnabled(idle && kind == SourceKind::kSerialPort);
  protocol_->setEnabled(idle && kind != SourceKind::kSimulatedDevice);
  const bool can_connect = kind != SourceKind::kReplayFile || !replay_path_.isEmpty();
  connect_->setText(idle ? tr("Connect") : tr("Disconnect"));
  connect_->setEnabled(!idle || can_connect);
  record_->setEnabled(!idle && kind != SourceKind::kReplayFile);
}

void ConnectionBar::onConnectClicked() {
  const bool idle = state_ == ConnectionState::kDisconnected || state_ == ConnectionState::kError;
  if (idle) {
    setConnectionState(ConnectionState::kConnecting);
    emit connectRequested(request());
  } else {
    if (recording_)
      onRecordClicked();
    emit disconnectRequested();
  }
}

void ConnectionBar::onRecordClicked() {
  if (!recording_) {
    QSettings settings;
    const QString folder = settings.value(QStringLiteral("record/folder")).toString();
    const QString name =
        QStringLiteral("session-%1.sins")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
    const QString path = QFileDialog::getSaveFileName(this, tr("Record the session to"),
                                                      folder + QLatin1Char('/') + name,
                                                      tr("SINS sessions (*.sins)"));
    if (path.isEmpty()) {
      record_->setChecked(false);
      return;
    }
    settings.setValue(QStringLiteral("record/folder"), QFileInfo(path).absolutePath());
    recording_ = true;
    record_->setChecked(true);
    record_->setText(tr("■ Stop recording"));
    emit recordRequested(path);
  } else {
    recording_ = false;
    record_->setChecked(false);
    record_->setText(tr("● Record"));
    emit recordRequested(QString());
  }
}

void ConnectionBar::setConnectionState(ConnectionState state, const QString& detail) {
  state_ = state;
  QString text = QString::fromUtf8(connectionStateText(state));
  if (!detail.isEmpty())
    text += QStringLiteral(" — ") + detail;
  state_label_->setText(
      QStringLiteral("<span style='color:%1;font-size:14pt'>●</span>&nbsp;<b>%2</b>")
          .arg(stateColour(state), text.toHtmlEscaped()));
  updateEnabled();
}

}  // namespace sins::ui
