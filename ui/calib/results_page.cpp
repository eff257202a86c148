#include "ui/calib/results_page.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/gl/point_cloud_view.hpp"
#include "ui/plot/time_series_plot.hpp"

namespace sins::ui {

ResultsPage::ResultsPage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("4. Result"));
  setSubTitle(
      tr("Each check passes or fails with the reason; only an accepted calibration can "
         "be exported."));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("resultSummary"));
  summary_->setWordWrap(true);
  QFont big = summary_->font();
  big.setPointSizeF(big.pointSizeF() * 1.25);
  big.setBold(true);
  summary_->setFont(big);
  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName(QStringLiteral("checksTable"));
  table_->setHorizontalHeaderLabels(
      {tr("Check"), tr("Value"), tr("Limit"), tr("Result"), tr("Why")});
  table_->horizontalHeader()->setSectionResizeMode(4, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setMaximumHeight(170);
  raw_ = new PointCloudView(this);
  raw_->setCaption(tr("Raw points with the fitted ellipsoid"));
  raw_->setShowCoverage(false);
  calibrated_ = new PointCloudView(this);
  calibrated_->setCaption(tr("Calibrated points (should be a sphere at the origin)"));
  calibrated_->setShowCoverage(false);
  magnitude_ = new plot::TimeSeriesPlot(tr("Field magnitude along the capture"), tr("|m| [µT]"),
                                        QStringLiteral("µT"), this);
  magnitude_->addTrace(tr("raw"), QColor(0xd6, 0x27, 0x28));
  magnitude_->addTrace(tr("calibrated"), QColor(0x1f, 0x77, 0xb4));
  magnitude_->setTimeWindow(0.0);
  magnitude_->setAutoYRange(2.0);
  magnitude_->setMinimumHeight(180);

  auto* clouds = new QHBoxLayout;
  clouds->addWidget(raw_);
  clouds->addWidget(calibrated_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(table_);
  layout->addLayout(clouds, 3);
  layout->addWidget(magnitude_, 2);
}

void ResultsPage::setResult(const CalibrationResultCard& card, const MagPointBatch& raw) {
  card_ = card;
  summary_->setText(QString::fromStdString(card.summary));
  summary_->setStyleSheet(card.accepted ? QStringLiteral("color:#2e7d32")
                                        : QStringLiteral("color:#c62828"));
  table_->setRowCount(static_cast<int>(card.checks.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const CalibrationCheck& c = card.checks[std::size_t(row)];
    const QStringList cells{QString::fromStdString(c.name), QString::fromStdString(c.value),
                            QString::fromStdString(c.limit), c.pass ? tr("PASS") : tr("FAIL"),
                            QString::fromStdString(c.reason)};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col == 3)
        item->setForeground(c.pass ? QColor(0x2e, 0x7d, 0x32) : QColor(0xc6, 0x28, 0x28));
      table_->setItem(row, col, item);
    }
  }
  table_->resizeColumnsToContents();

  raw_->clearPoints();
  raw_->appendPoints(raw);
  raw_->setEllipsoid(card.fit);
  raw_->fitView();
  MagPointBatch calibrated;
  calibrated.mag_sensor_uT = card.calibrated_uT;
  calibrated.t_s = card.t_s;
  calibrated_->clearPoints();
  calibrated_->appendPoints(calibrated);
  EllipsoidFit sphere;
  sphere.valid = card.fit.valid;
  sphere.field_uT = card.fit.field_uT;
  sphere.shape = {card.fit.field_uT, 0, 0, 0, card.fit.field_uT, 0, 0, 0, card.fit.field_uT};
  calibrated_->setEllipsoid(sphere);
  calibrated_->fitView();

  magnitude_->clear();
  const std::size_t n = std::min(
      {card.t_s.size(), card.magnitude_raw_uT.size(), card.magnitude_calibrated_uT.size()});
  for (std::size_t i = 0; i < n; ++i)
    magnitude_->appendRow(card.t_s[i], {card.magnitude_raw_uT[i], card.magnitude_calibrated_uT[i]});
  magnitude_->redrawNow();
  emit completeChanged();
}

QString ResultsPage::summaryText() const {
  return summary_->text();
}

}  // namespace sins::ui
