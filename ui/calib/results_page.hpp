#pragma once
// Wizard step 4: the metrics card (pass/fail per check with the reason in words), raw and
// calibrated clouds with the fitted ellipsoid as a wireframe (the article's Figs. 1-2), and |m|
// before and after along the capture (Fig. 3). A rejected result cannot go on to export.
#include <QWizardPage>

#include "ui/model/mag_point_batch.hpp"

class QLabel;
class QTableWidget;

namespace sins::ui {

class PointCloudView;
namespace plot {
class TimeSeriesPlot;
}

class ResultsPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ResultsPage(QWidget* parent = nullptr);
  bool isComplete() const override { return card_.accepted; }
  bool validatePage() override { return card_.accepted; }

  /// `raw` is the captured cloud (the capture page's points) to show beside the calibrated one.
  void setResult(const CalibrationResultCard& card, const MagPointBatch& raw);

  QString summaryText() const;
  QTableWidget* checksTable() const { return table_; }
  plot::TimeSeriesPlot* magnitudePlot() const { return magnitude_; }

 private:
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  PointCloudView* raw_ = nullptr;
  PointCloudView* calibrated_ = nullptr;
  plot::TimeSeriesPlot* magnitude_ = nullptr;
  CalibrationResultCard card_;
};

}  // namespace sins::ui
