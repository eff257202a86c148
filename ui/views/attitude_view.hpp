#pragma once
// Roll, pitch and yaw against time next to the 3-D attitude view (body box, axes, g and B).
#include "ui/views/live_view.hpp"

namespace sins::ui {

class AttitudeGlView;

class AttitudeView : public LiveView {
  Q_OBJECT
 public:
  explicit AttitudeView(QWidget* parent = nullptr);
  void appendBatch(const FusionBatch& batch) override;
  std::vector<plot::TimeSeriesPlot*> timePlots() const override { return {angles_}; }

  plot::TimeSeriesPlot* anglesPlot() const { return angles_; }
  AttitudeGlView* glView() const { return gl_; }

 private:
  plot::TimeSeriesPlot* angles_ = nullptr;
  AttitudeGlView* gl_ = nullptr;
};

}  // namespace sins::ui
