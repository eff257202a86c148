#include "ui/calib/hold_still_page.hpp"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace sins::ui {

HoldStillPage::HoldStillPage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("2. Hold still"));
  setSubTitle(tr("Lay the board flat on the table and do not touch it."));
  start_ = new QPushButton(tr("Start the hold"), this);
  start_->setObjectName(QStringLiteral("startHold"));
  status_ = new QLabel(tr("Press 'Start the hold' when the board lies still."), this);
  status_->setWordWrap(true);
  QFont big = status_->font();
  big.setPointSizeF(big.pointSizeF() * 1.2);
  status_->setFont(big);
  table_ = new QLabel(this);
  table_->setTextFormat(Qt::RichText);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(start_, 0, Qt::AlignLeft);
  layout->addWidget(status_);
  layout->addWidget(table_);
  layout->addStretch(1);
  connect(start_, &QPushButton::clicked, this, [this] {
    setRunning(true);
    emit startRequested();
  });
}

void HoldStillPage::setRunning(bool running) {
  start_->setEnabled(!running);
  if (running)
    status_->setText(tr("Measuring… keep the board still."));
}

void HoldStillPage::setResult(const StillnessResult& r) {
  result_ = r;
  setRunning(false);
  start_->setText(tr("Repeat the hold"));
  const QString colour = r.still ? QStringLiteral("#2e7d32") : QStringLiteral("#c62828");
  const QString message = !r.message.empty()
                              ? QString::fromStdString(r.message)
                              : (r.still ? tr("The board was still.")
                                         : tr("The board was not still; lay it flat and repeat."));
  status_->setText(QStringLiteral("<span style='color:%1'><b>%2</b></span>")
                       .arg(colour, message.toHtmlEscaped()));
  constexpr double kRadToDeg = 57.295779513082320876798;
  const double g = 9.80665;
  table_->setText(tr("<table cellspacing='6'>"
                     "<tr><td>Duration</td><td align='right'>%1 s</td></tr>"
                     "<tr><td>Gyro bias x / y / z</td><td align='right'>%2 / %3 / %4 °/s</td></tr>"
                     "<tr><td>|a|</td><td align='right'>%5 m/s² (%6 g)</td></tr>"
                     "<tr><td>Gyro noise (1σ)</td><td align='right'>%7 °/s</td></tr>"
                     "<tr><td>Accel noise (1σ)</td><td align='right'>%8 m/s²</td></tr>"
                     "<tr><td>Mag noise (1σ)</td><td align='right'>%9 µT</td></tr></table>")
                      .arg(r.duration_s, 0, 'f', 1)
                      .arg(r.gyro_bias_body_rad_s[0] * kRadToDeg, 0, 'f', 3)
                      .arg(r.gyro_bias_body_rad_s[1] * kRadToDeg, 0, 'f', 3)
                      .arg(r.gyro_bias_body_rad_s[2] * kRadToDeg, 0, 'f', 3)
                      .arg(r.acc_norm_m_s2, 0, 'f', 3)
                      .arg(r.acc_norm_m_s2 / g, 0, 'f', 4)
                      .arg(r.gyro_noise_rad_s * kRadToDeg, 0, 'f', 4)
                      .arg(r.acc_noise_m_s2, 0, 'f', 4)
                      .arg(r.mag_noise_uT, 0, 'f', 3));
  emit completeChanged();
}

QString HoldStillPage::resultText() const {
  return status_->text();
}

}  // namespace sins::ui
