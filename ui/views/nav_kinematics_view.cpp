#include "ui/views/nav_kinematics_view.hpp"

#include <QCheckBox>
#include <QVBoxLayout>

#include "ui/plot/time_series_plot.hpp"
#include "ui/views/palette.hpp"

namespace sins::ui {

NavKinematicsView::NavKinematicsView(QWidget* parent) : LiveView(parent) {
  const QString unit_acc = QStringLiteral("m/s²");
  acceleration_ = new plot::TimeSeriesPlot(tr("Acceleration a_n, baseline cancelled"),
                                           tr("a [m/s²]"), unit_acc, this);
  acceleration_->addTrace(QStringLiteral("x"), palette::axisX());
  acceleration_->addTrace(QStringLiteral("y"), palette::axisY());
  acceleration_->addTrace(QStringLiteral("z"), palette::axisZ());
  acceleration_->addTrace(tr("baseline x"), palette::axisX().lighter(150));
  acceleration_->addTrace(tr("baseline y"), palette::axisY().lighter(150));
  acceleration_->addTrace(tr("baseline z"), palette::axisZ().lighter(150));
  acceleration_->setAutoYRange(0.2);

  raw_acceleration_ = new plot::TimeSeriesPlot(tr("Acceleration a_n, raw projection"),
                                               tr("a [m/s²]"), unit_acc, this);
  raw_acceleration_->addTrace(QStringLiteral("x"), palette::axisX());
  raw_acceleration_->addTrace(QStringLiteral("y"), palette::axisY());
  raw_acceleration_->addTrace(QStringLiteral("z"), palette::axisZ());
  raw_acceleration_->setAutoYRange(0.2);
  raw_acceleration_->setVisible(false);

  velocity_ =
      new plot::TimeSeriesPlot(tr("Velocity v_n"), tr("v [m/s]"), QStringLiteral("m/s"), this);
  velocity_->addTrace(QStringLiteral("x"), palette::axisX());
  velocity_->addTrace(QStringLiteral("y"), palette::axisY());
  velocity_->addTrace(QStringLiteral("z"), palette::axisZ());
  velocity_->setAutoYRange(0.1);

  for (auto* p : {acceleration_, raw_acceleration_, velocity_})
    zupt_category_ = p->addSpanCategory(tr("ZUPT"), palette::zupt());

  show_raw_ = new QCheckBox(tr("Show the raw projection (before baseline cancellation)"), this);
  connect(show_raw_, &QCheckBox::toggled, raw_acceleration_, &QWidget::setVisible);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  layout->addWidget(show_raw_);
  layout->addWidget(raw_acceleration_, 1);
  layout->addWidget(acceleration_, 1);
  layout->addWidget(velocity_, 1);
}

void NavKinematicsView::appendBatch(const FusionBatch& batch) {
  for (const FusionFrame& f : batch) {
    const auto& a = f.acc_nav_corrected_m_s2;
    const auto& b = f.acc_nav_baseline_m_s2;
    acceleration_->appendRow(
        f.t_s, {float(a[0]), float(a[1]), float(a[2]), float(b[0]), float(b[1]), float(b[2])});
    const auto& r = f.acc_nav_raw_m_s2;
    raw_acceleration_->appendRow(f.t_s, {float(r[0]), float(r[1]), float(r[2])});
    const auto& v = f.vel_nav_m_s;
    velocity_->appendRow(f.t_s, {float(v[0]), float(v[1]), float(v[2])});
    for (auto* p : {acceleration_, raw_acceleration_, velocity_})
      p->setSpanActive(zupt_category_, f.t_s, f.zupt_active);
  }
}

}  // namespace sins::ui
