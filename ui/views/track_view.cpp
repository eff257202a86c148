#include "ui/views/track_view.hpp"

#include <QHBoxLayout>

#include "ui/plot/time_series_plot.hpp"
#include "ui/plot/xy_track_plot.hpp"
#include "ui/views/palette.hpp"

namespace sins::ui {

TrackView::TrackView(QWidget* parent) : LiveView(parent) {
  top_ = new plot::XYTrackPlot(tr("Track, top view"), tr("X (nav) [m]"), tr("Y (nav) [m]"), this);
  position_ = new plot::TimeSeriesPlot(tr("Position p_n"), tr("p [m]"), QStringLiteral("m"), this);
  position_->addTrace(QStringLiteral("X"), palette::axisX());
  position_->addTrace(QStringLiteral("Y"), palette::axisY());
  position_->addTrace(QStringLiteral("Z"), palette::axisZ());
  position_->setAutoYRange(0.5);
  position_->setTimeWindow(0.0);  // the whole walk by default
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(top_, 1);
  layout->addWidget(position_, 1);
}

void TrackView::appendBatch(const FusionBatch& batch) {
  for (const FusionFrame& f : batch) {
    const auto& p = f.pos_nav_m;
    position_->appendRow(f.t_s, {float(p[0]), float(p[1]), float(p[2])});
    top_->appendPoint(p[0], p[1]);
  }
}

void TrackView::setPaused(bool paused) {
  LiveView::setPaused(paused);
  top_->setPaused(paused);
}

void TrackView::clear() {
  LiveView::clear();
  top_->clear();
}

}  // namespace sins::ui
