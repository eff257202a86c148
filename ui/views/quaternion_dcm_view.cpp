#include "ui/views/quaternion_dcm_view.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QWidget>

#include "ui/plot/time_series_plot.hpp"
#include "ui/views/palette.hpp"

namespace sins::ui {

QuaternionDcmView::QuaternionDcmView(QWidget* parent) : LiveView(parent) {
  quaternion_ =
      new plot::TimeSeriesPlot(tr("Attitude quaternion q_nav_body"), tr("q [–]"), QString(), this);
  quaternion_->addTrace(QStringLiteral("w"), palette::scalar());
  quaternion_->addTrace(QStringLiteral("x"), palette::axisX());
  quaternion_->addTrace(QStringLiteral("y"), palette::axisY());
  quaternion_->addTrace(QStringLiteral("z"), palette::axisZ());
  quaternion_->setYRange(-1.05, 1.05);
  quaternion_->setReadoutDecimals(4);

  auto* grid_holder = new QWidget(this);
  auto* grid = new QGridLayout(grid_holder);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      auto* p = new plot::TimeSeriesPlot(QStringLiteral("C%1%2").arg(r + 1).arg(c + 1),
                                         QStringLiteral("[–]"), QString(), grid_holder);
      p->addTrace(QStringLiteral("C%1%2").arg(r + 1).arg(c + 1),
                  r == c ? palette::scalar() : palette::axisZ());
      p->setCompact(true);
      p->setYRange(-1.05, 1.05);
      p->setReadoutDecimals(4);
      dcm_[std::size_t(r * 3 + c)] = p;
      grid->addWidget(p, r, c);
    }
  }
  grid_holder->setToolTip(tr("Direction cosine matrix C_b^n (body to navigation), row-major"));

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(quaternion_, 2);
  layout->addWidget(grid_holder, 3);
}

void QuaternionDcmView::appendBatch(const FusionBatch& batch) {
  for (const FusionFrame& f : batch) {
    const std::array<float, 4> q{float(f.q_nav_body[0]), float(f.q_nav_body[1]),
                                 float(f.q_nav_body[2]), float(f.q_nav_body[3])};
    quaternion_->appendRow(f.t_s, q.data());
    for (std::size_t i = 0; i < 9; ++i) {
      const float c = float(f.C_nav_body[i]);
      dcm_[i]->appendRow(f.t_s, &c);
    }
  }
}

std::vector<plot::TimeSeriesPlot*> QuaternionDcmView::timePlots() const {
  std::vector<plot::TimeSeriesPlot*> plots{quaternion_};
  plots.insert(plots.end(), dcm_.begin(), dcm_.end());
  return plots;
}

}  // namespace sins::ui
