#pragma once
// The common face of the live views: they take fusion batches and forward the plot controls.
#include <QWidget>

#include <vector>

#include "ui/model/fusion_frame.hpp"

namespace sins::ui {

namespace plot {
class TimeSeriesPlot;
}

class LiveView : public QWidget {
  Q_OBJECT
 public:
  using QWidget::QWidget;
  virtual void appendBatch(const FusionBatch& batch) = 0;
  /// Every strip chart of the view, for the shared time window / pause / export controls.
  virtual std::vector<plot::TimeSeriesPlot*> timePlots() const = 0;
  virtual void setTimeWindow(double seconds);
  virtual void setPaused(bool paused);
  virtual void clear();
};

}  // namespace sins::ui
