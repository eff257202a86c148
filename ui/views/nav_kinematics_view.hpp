#pragma once
// Navigation-frame acceleration and velocity (the article's Figs. 8-11): acceleration after
// baseline cancellation with the baseline estimate drawn, the raw projection on request, and the
// velocity, with ZUPT periods shaded on both.
#include "ui/views/live_view.hpp"

class QCheckBox;

namespace sins::ui {

class NavKinematicsView : public LiveView {
  Q_OBJECT
 public:
  explicit NavKinematicsView(QWidget* parent = nullptr);
  void appendBatch(const FusionBatch& batch) override;
  std::vector<plot::TimeSeriesPlot*> timePlots() const override {
    return {acceleration_, raw_acceleration_, velocity_};
  }

  plot::TimeSeriesPlot* accelerationPlot() const { return acceleration_; }
  plot::TimeSeriesPlot* rawAccelerationPlot() const { return raw_acceleration_; }
  plot::TimeSeriesPlot* velocityPlot() const { return velocity_; }
  int zuptCategory() const { return zupt_category_; }

 private:
  plot::TimeSeriesPlot* acceleration_ = nullptr;
  plot::TimeSeriesPlot* raw_acceleration_ = nullptr;
  plot::TimeSeriesPlot* velocity_ = nullptr;
  QCheckBox* show_raw_ = nullptr;
  int zupt_category_ = 0;
};

}  // namespace sins::ui
