#pragma once
// When the AHRS used or rejected the accelerometer and the magnetometer, and why: two lanes of
// coloured spans (accelerometer on top, magnetometer below), one colour per reason, plus a
// third lane for zero-velocity updates.
#include <array>

#include <QLabel>

#include "ui/views/live_view.hpp"

namespace sins::ui {

class GateTimelineView : public LiveView {
  Q_OBJECT
 public:
  explicit GateTimelineView(QWidget* parent = nullptr);
  void appendBatch(const FusionBatch& batch) override;
  std::vector<plot::TimeSeriesPlot*> timePlots() const override { return {timeline_}; }

  plot::TimeSeriesPlot* timelinePlot() const { return timeline_; }
  /// Span category of a gate state in the accelerometer (acc = true) or magnetometer lane.
  int category(bool acc, GateState state) const;
  QString stateText() const { return state_->text(); }

 private:
  static constexpr std::size_t kStates = 6;  // GateState values
  plot::TimeSeriesPlot* timeline_ = nullptr;
  std::array<int, kStates> acc_category_{};
  std::array<int, kStates> mag_category_{};
  int zupt_category_ = -1;
  QLabel* state_ = nullptr;
};

}  // namespace sins::ui
