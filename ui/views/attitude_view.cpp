#include "ui/views/attitude_view.hpp"

#include <QHBoxLayout>

#include "ui/gl/attitude_gl_view.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/views/palette.hpp"

namespace sins::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
}

AttitudeView::AttitudeView(QWidget* parent) : LiveView(parent) {
  angles_ = new plot::TimeSeriesPlot(tr("Euler angles (Z-Y-X)"), tr("angle [°]"),
                                     QStringLiteral("°"), this);
  angles_->addTrace(tr("roll"), palette::axisX());
  angles_->addTrace(tr("pitch"), palette::axisY());
  angles_->addTrace(tr("yaw"), palette::axisZ());
  angles_->setAutoYRange(10.0);
  angles_->setReadoutDecimals(2);
  gl_ = new AttitudeGlView(this);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(angles_, 3);
  layout->addWidget(gl_, 2);
}

void AttitudeView::appendBatch(const FusionBatch& batch) {
  for (const FusionFrame& f : batch)
    angles_->appendRow(f.t_s, {float(f.roll_rad * kRadToDeg), float(f.pitch_rad * kRadToDeg),
                               float(f.yaw_rad * kRadToDeg)});
  if (!batch.empty())
    gl_->setAttitude(batch.back());
}

}  // namespace sins::ui
