#include "ui/calib/verify_page.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

#include "ui/plot/time_series_plot.hpp"

namespace sins::ui {

VerifyPage::VerifyPage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("5. Verify (optional)"));
  setSubTitle(
      tr("Turn the board again with the new calibration applied: |m| should stay "
         "constant whatever the orientation."));
  start_ = new QPushButton(tr("Start verification"), this);
  auto* stop = new QPushButton(tr("Stop"), this);
  plot_ = new plot::TimeSeriesPlot(tr("Calibrated field magnitude"), tr("|m| [µT]"),
                                   QStringLiteral("µT"), this);
  plot_->addTrace(tr("|m| calibrated"), QColor(0x1f, 0x77, 0xb4));
  plot_->setTimeWindow(60.0);
  plot_->setAutoYRange(2.0);
  spread_ = new QLabel(tr("No samples yet."), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(stop);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(plot_, 1);
  layout->addWidget(spread_);
  connect(start_, &QPushButton::clicked, this, [this] {
    plot_->clear();
    n_ = 0;
    emit startRequested();
  });
  connect(stop, &QPushButton::clicked, this, &VerifyPage::stopRequested);
}

void VerifyPage::appendMagnitude(double t_s, double magnitude_uT) {
  plot_->appendRow(t_s, {float(magnitude_uT)});
  if (n_ == 0)
    min_ = max_ = magnitude_uT;
  min_ = std::min(min_, magnitude_uT);
  max_ = std::max(max_, magnitude_uT);
  sum_ = (n_ == 0 ? 0.0 : sum_) + magnitude_uT;
  ++n_;
  if (n_ % 50 == 1)
    spread_->setText(tr("mean %1 µT, spread (max − min) %2 µT over %3 samples")
                         .arg(sum_ / double(n_), 0, 'f', 2)
                         .arg(max_ - min_, 0, 'f', 2)
                         .arg(n_));
}

QString VerifyPage::spreadText() const {
  return spread_->text();
}

}  // namespace sins::ui
