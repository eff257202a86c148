#pragma once
// Wizard step 5 (optional): rotate again with the new calibration applied; |m| should stay flat.
#include <QWizardPage>

class QLabel;
class QPushButton;

namespace sins::ui {

namespace plot {
class TimeSeriesPlot;
}

class VerifyPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit VerifyPage(QWidget* parent = nullptr);
  /// One calibrated magnitude sample; the page shows the spread so far.
  void appendMagnitude(double t_s, double magnitude_uT);
  plot::TimeSeriesPlot* magnitudePlot() const { return plot_; }
  QString spreadText() const;

 signals:
  void startRequested();
  void stopRequested();

 private:
  plot::TimeSeriesPlot* plot_ = nullptr;
  QLabel* spread_ = nullptr;
  QPushButton* start_ = nullptr;
  double min_ = 0, max_ = 0, sum_ = 0;
  long long n_ = 0;
};

}  // namespace sins::ui
