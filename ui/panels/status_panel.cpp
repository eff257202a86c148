#include "ui/panels/status_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>

namespace sins::ui {

QLabel* StatusPanel::field(const QString& tip) {
  auto* label = new QLabel(this);
  label->setToolTip(tip);
  label->setFrameShape(QFrame::StyledPanel);
  label->setFrameShadow(QFrame::Sunken);
  label->setContentsMargins(6, 0, 6, 0);
  QFont mono = label->font();
  mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
  mono.setPointSizeF(8.5);
  label->setFont(mono);
  return label;
}

StatusPanel::StatusPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("StatusPanel"));
  imu_ = field(tr("IMU samples received per second (ADIS16470)"));
  mag_ = field(tr("Magnetometer samples received per second (RM3100)"));
  lost_ = field(tr("Samples missing from the device's data counter"));
  crc_ = field(tr("Frames dropped because their CRC did not match"));
  cpu_ = field(tr("CPU time of the acquisition and fusion worker thread"));
  ui_ = field(tr("Plot redraws per second (coalesced; at most ~30)"));
  recording_ = field(tr("Session recording"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  for (QLabel* l : {recording_, imu_, mag_, lost_, crc_, cpu_, ui_})
    layout->addWidget(l);
  setLinkStatus(LinkStatus{});
  setUiRate(0.0);
}

void StatusPanel::setLinkStatus(const LinkStatus& s) {
  imu_->setText(tr("IMU %1 Hz").arg(s.imu_rate_hz, 6, 'f', 1));
  mag_->setText(tr("Mag %1 Hz").arg(s.mag_rate_hz, 5, 'f', 1));
  lost_->setText(tr("lost %1").arg(s.lost_samples));
  lost_->setStyleSheet(s.lost_samples > 0 ? QStringLiteral("color:#c62828") : QString());
  crc_->setText(tr("CRC errors %1").arg(s.crc_errors));
  crc_->setStyleSheet(s.crc_errors > 0 ? QStringLiteral("color:#c62828") : QString());
  cpu_->setText(tr("worker CPU %1 %").arg(s.worker_cpu_percent, 5, 'f', 1));
  recording_->setText(s.recording ? tr("● REC") : tr("not recording"));
  recording_->setStyleSheet(s.recording ? QStringLiteral("color:#c62828;font-weight:bold")
                                        : QStringLiteral("color:#777"));
}

void StatusPanel::setUiRate(double redraws_per_s) {
  ui_->setText(tr("UI %1 fps").arg(redraws_per_s, 4, 'f', 1));
}

QString StatusPanel::text() const {
  QStringList parts;
  for (QLabel* l : {recording_, imu_, mag_, lost_, crc_, cpu_, ui_})
    parts << l->text();
  return parts.join(QStringLiteral(" | "));
}

}  // namespace sins::ui
