#pragma once
// The article's Fig. 14: the attitude quaternion q(t) (4 traces) and the DCM C_b^n as a 3x3 grid
// of small plots, element (i, j) in row i, column j.
#include <array>

#include "ui/views/live_view.hpp"

namespace sins::ui {

class QuaternionDcmView : public LiveView {
  Q_OBJECT
 public:
  explicit QuaternionDcmView(QWidget* parent = nullptr);
  void appendBatch(const FusionBatch& batch) override;
  std::vector<plot::TimeSeriesPlot*> timePlots() const override;

  plot::TimeSeriesPlot* quaternionPlot() const { return quaternion_; }
  plot::TimeSeriesPlot* dcmPlot(int row, int column) const {
    return dcm_[std::size_t(row * 3 + column)];
  }

 private:
  plot::TimeSeriesPlot* quaternion_ = nullptr;
  std::array<plot::TimeSeriesPlot*, 9> dcm_{};
};

}  // namespace sins::ui
