#pragma once
// Dead-reckoning track: top view X-Y at equal scale and X/Y/Z against time (Fig. 15).
#include "ui/views/live_view.hpp"

namespace sins::ui {

namespace plot {
class XYTrackPlot;
}

class TrackView : public LiveView {
  Q_OBJECT
 public:
  explicit TrackView(QWidget* parent = nullptr);
  void appendBatch(const FusionBatch& batch) override;
  std::vector<plot::TimeSeriesPlot*> timePlots() const override { return {position_}; }
  void setPaused(bool paused) override;
  void clear() override;

  plot::XYTrackPlot* topView() const { return top_; }
  plot::TimeSeriesPlot* positionPlot() const { return position_; }

 private:
  plot::XYTrackPlot* top_ = nullptr;
  plot::TimeSeriesPlot* position_ = nullptr;
};

}  // namespace sins::ui
