#include "ui/views/gate_timeline_view.hpp"

#include <QVBoxLayout>

#include <limits>

#include "ui/plot/time_series_plot.hpp"
#include "ui/views/palette.hpp"

namespace sins::ui {
namespace {

QColor colourOf(GateState state) {
  switch (state) {
    case GateState::kUsed:
      return palette::used();
    case GateState::kRejectedMagnitude:
      return palette::rejected();
    case GateState::kRejectedDip:
      return palette::dip();
    case GateState::kRejectedInnovation:
      return palette::innovation();
    case GateState::kNoHeading:
      return palette::innovation().lighter(150);
    case GateState::kRejectedRecovering:
      return palette::recovering();
    case GateState::kSuspendedMotion:
      return palette::suspended();
    case GateState::kNotAvailable:
      break;
  }
  return QColor(Qt::transparent);
}

QString legendHtml() {
  QStringList items;
  for (GateState s : {GateState::kUsed, GateState::kRejectedMagnitude, GateState::kRejectedDip,
                      GateState::kRejectedInnovation, GateState::kNoHeading,
                      GateState::kRejectedRecovering, GateState::kSuspendedMotion})
    items << QStringLiteral("<span style='color:%1'>■</span>&nbsp;%2")
                 .arg(colourOf(s).name(), QString::fromUtf8(gateStateText(s)));
  items << QStringLiteral("<span style='color:%1'>■</span>&nbsp;ZUPT").arg(palette::zupt().name());
  return items.join(QStringLiteral("&nbsp;&nbsp; "));
}

}  // namespace

GateTimelineView::GateTimelineView(QWidget* parent) : LiveView(parent) {
  timeline_ = new plot::TimeSeriesPlot(
      tr("Gates: accelerometer (top lane), magnetometer (middle), ZUPT (bottom)"), tr("lane"),
      QString(), this);
  // One invisible trace carries the time axis; the content is in the spans.
  timeline_->addTrace(QStringLiteral("t"), QColor(Qt::transparent));
  timeline_->setYRange(0.0, 1.0);
  timeline_->setReadoutVisible(false);
  timeline_->setLegendVisible(false);
  for (std::size_t i = 1; i < kStates; ++i) {  // kNotAvailable draws nothing
    const auto s = static_cast<GateState>(i);
    acc_category_[i] =
        timeline_->addSpanCategory(QString::fromUtf8(gateStateText(s)), colourOf(s), 0.68, 0.95);
    mag_category_[i] =
        timeline_->addSpanCategory(QString::fromUtf8(gateStateText(s)), colourOf(s), 0.37, 0.64);
  }
  acc_category_[0] = mag_category_[0] = -1;
  zupt_category_ = timeline_->addSpanCategory(tr("ZUPT"), palette::zupt(), 0.06, 0.33);

  auto* legend = new QLabel(legendHtml(), this);
  legend->setTextFormat(Qt::RichText);
  state_ = new QLabel(tr("no data"), this);
  QFont mono = state_->font();
  mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
  mono.setPointSizeF(8.5);
  state_->setFont(mono);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  layout->addWidget(legend);
  layout->addWidget(state_);
  layout->addWidget(timeline_, 1);
}

int GateTimelineView::category(bool acc, GateState state) const {
  const auto i = static_cast<std::size_t>(state);
  if (i >= kStates)
    return -1;
  return acc ? acc_category_[i] : mag_category_[i];
}

void GateTimelineView::appendBatch(const FusionBatch& batch) {
  const float none = std::numeric_limits<float>::quiet_NaN();
  for (const FusionFrame& f : batch) {
    timeline_->appendRow(f.t_s, &none);
    for (std::size_t i = 1; i < kStates; ++i) {
      const auto s = static_cast<GateState>(i);
      // A lane keeps its last state while that sensor has no new sample.
      if (f.acc_gate != GateState::kNotAvailable)
        timeline_->setSpanActive(acc_category_[i], f.t_s, f.acc_gate == s);
      if (f.mag_gate != GateState::kNotAvailable)
        timeline_->setSpanActive(mag_category_[i], f.t_s, f.mag_gate == s);
    }
    timeline_->setSpanActive(zupt_category_, f.t_s, f.zupt_active);
  }
  if (!batch.empty()) {
    const FusionFrame& f = batch.back();
    state_->setText(tr("t = %1 s   accelerometer: %2   magnetometer: %3   ZUPT: %4")
                        .arg(f.t_s, 0, 'f', 2)
                        .arg(QString::fromUtf8(gateStateText(f.acc_gate)),
                             QString::fromUtf8(gateStateText(f.mag_gate)),
                             QString::fromUtf8(zuptRuleText(f.zupt_rule))));
  }
}

}  // namespace sins::ui
