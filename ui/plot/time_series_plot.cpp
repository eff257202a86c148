#include "ui/plot/time_series_plot.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QContextMenuEvent>
#include <QFile>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMenu>
#include <QTextStream>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/plot/chart_style.hpp"

namespace sins::ui::plot {

TimeSeriesPlot::TimeSeriesPlot(const QString& title, const QString& y_title, const QString& unit,
                               QWidget* parent, TimeSeriesStoreCapacity capacity)
    : QWidget(parent), title_(title), unit_(unit), capacity_(capacity) {
  chart_ = new QChart();
  styleChart(chart_, title);
  axis_t_ = new QValueAxis(chart_);
  axis_y_ = new QValueAxis(chart_);
  axis_band_ = new QValueAxis(chart_);
  styleAxis(axis_t_, tr("t [s]"));
  styleAxis(axis_y_, y_title);
  axis_band_->setRange(0.0, 1.0);
  axis_band_->setVisible(false);
  chart_->addAxis(axis_t_, Qt::AlignBottom);
  chart_->addAxis(axis_y_, Qt::AlignLeft);
  chart_->addAxis(axis_band_, Qt::AlignRight);
  axis_t_->setRange(0.0, window_s_);
  axis_y_->setRange(-1.0, 1.0);

  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing, false);  // software rendering: 3x cheaper
  view_->setContextMenuPolicy(Qt::NoContextMenu);       // the widget's own menu handles it
  readout_ = new QLabel(this);
  readout_->setTextFormat(Qt::RichText);
  readout_->setObjectName(QStringLiteral("readout"));
  QFont mono = readout_->font();
  mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
  mono.setPointSizeF(8.5);
  readout_->setFont(mono);
  readout_->setContentsMargins(6, 2, 6, 0);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(readout_);
  layout->addWidget(view_, 1);
  setMinimumSize(220, 140);

  timer_.setInterval(33);  // ~30 Hz: faster is invisible, slower looks jerky
  connect(&timer_, &QTimer::timeout, this, &TimeSeriesPlot::onTimer);
  timer_.start();
}

TimeSeriesPlot::~TimeSeriesPlot() = default;

int TimeSeriesPlot::addTrace(const QString& name, const QColor& colour) {
  Q_ASSERT(!store_);
  auto* series = new QLineSeries(chart_);
  series->setName(name);
  QPen pen(colour);
  pen.setWidthF(1.4);
  series->setPen(pen);
  chart_->addSeries(series);
  series->attachAxis(axis_t_);
  series->attachAxis(axis_y_);
  traces_.push_back({name, colour, series});
  return static_cast<int>(traces_.size()) - 1;
}

int TimeSeriesPlot::addSpanCategory(const QString& name, const QColor& colour, double band_lo,
                                    double band_hi) {
  SpanCategory category;
  category.name = name;
  category.colour = colour;
  category.band_lo = band_lo;
  category.band_hi = band_hi;
  category.upper = new QLineSeries(chart_);
  category.lower = new QLineSeries(chart_);
  category.area = new QAreaSeries(category.upper, category.lower);
  category.area->setName(name);
  QColor fill = colour;
  fill.setAlpha(70);
  category.area->setBrush(fill);
  category.area->setPen(Qt::NoPen);
  chart_->addSeries(category.area);
  category.area->attachAxis(axis_t_);
  category.area->attachAxis(axis_band_);
  span_categories_.push_back(std::move(category));
  return static_cast<int>(span_categories_.size()) - 1;
}

void TimeSeriesPlot::ensureStore() {
  if (!store_) {
    store_ = std::make_unique<TimeSeriesStore>(traces_.size(), capacity_);
    row_scratch_.resize(traces_.size());
  }
}

void TimeSeriesPlot::appendRow(double t_s, const float* values) {
  ensureStore();
  if (store_->append(t_s, values))
    dirty_ = true;
}

void TimeSeriesPlot::appendRow(double t_s, std::initializer_list<float> values) {
  ensureStore();
  std::fill(row_scratch_.begin(), row_scratch_.end(), std::numeric_limits<float>::quiet_NaN());
  std::copy_n(values.begin(), std::min(values.size(), row_scratch_.size()), row_scratch_.begin());
  appendRow(t_s, row_scratch_.data());
}

void TimeSeriesPlot::setSpanActive(int category, double t_s, bool active) {
  if (category < 0 || category >= static_cast<int>(span_categories_.size()))
    return;
  SpanCategory& c = span_categories_[static_cast<std::size_t>(category)];
  if (active) {
    if (c.open && !c.spans.empty()) {
      c.spans.back().end = std::max(c.spans.back().end, t_s);
    } else {
      if (c.spans.size() >= kMaxSpans)
        c.spans.pop_front();
      c.spans.push_back({t_s, t_s});
      c.open = true;
    }
    dirty_ = true;
  } else if (c.open) {
    c.spans.back().end = std::max(c.spans.back().end, t_s);
    c.open = false;
    dirty_ = true;
  }
}

void TimeSeriesPlot::clear() {
  if (store_)
    store_->clear();
  for (auto& c : span_categories_) {
    c.spans.clear();
    c.open = false;
  }
  dirty_ = true;
  redrawNow();
}

void TimeSeriesPlot::setTimeWindow(double seconds) {
  window_s_ = std::max(0.0, seconds);
  dirty_ = true;
}

void TimeSeriesPlot::setPaused(bool paused) {
  paused_ = paused;
  chart_->setTitle(paused ? title_ + tr("  (paused)") : title_);
  if (!paused)
    dirty_ = true;
}

void TimeSeriesPlot::setYRange(double lo, double hi) {
  auto_y_ = false;
  axis_y_->setRange(lo, hi);
}

void TimeSeriesPlot::setAutoYRange(double min_span) {
  auto_y_ = true;
  min_y_span_ = min_span;
  dirty_ = true;
}

void TimeSeriesPlot::setReadoutVisible(bool visible) {
  readout_->setVisible(visible);
}

void TimeSeriesPlot::setLegendVisible(bool visible) {
  chart_->legend()->setVisible(visible);
}

void TimeSeriesPlot::setCompact(bool compact) {
  compact_ = compact;
  styleCompact(chart_, axis_t_, axis_y_, compact);
  setMinimumSize(compact ? 120 : 220, compact ? 90 : 140);
}

void TimeSeriesPlot::onTimer() {
  if (dirty_ && !paused_ && isVisible())
    redrawNow();
}

void TimeSeriesPlot::redrawNow() {
  dirty_ = false;
  ++redraw_count_;
  const bool has_data = store_ && !store_->empty();
  const double first = has_data ? store_->firstTime() : 0.0;
  const double last = has_data ? store_->lastTime() : 0.0;
  // The time axis moves in steps (a twentieth of the window, or +25 % for the whole session):
  // relaying out axis labels is the most expensive part of a Qt Charts redraw, so it happens a
  // few times a second while the traces still update at the timer's rate.
  double x0, x1;
  if (window_s_ > 0.0) {
    const double step = window_s_ / 20.0;
    x1 = std::max(first + window_s_, std::ceil(last / step) * step);
    x0 = x1 - window_s_;
  } else {
    x0 = first;
    x1 = axis_t_->max();
    if (!(x1 >= last) || axis_t_->min() != first || x1 > first + 2.0 * std::max(1.0, last - first))
      x1 = first + 1.25 * std::max(1.0, last - first);
  }
  const int columns = std::max(50, static_cast<int>(chart_->plotArea().width()));

  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < traces_.size(); ++k) {
    QList<QPointF> points;
    if (has_data) {
      const std::vector<PlotPoint> decimated = store_->extract(k, x0, x1, columns);
      points.reserve(static_cast<qsizetype>(decimated.size()));
      for (const PlotPoint& p : decimated) {
        points.append(QPointF(p.t, p.v));
        y_lo = std::min(y_lo, p.v);
        y_hi = std::max(y_hi, p.v);
      }
    }
    traces_[k].series->replace(points);
  }
  if (axis_t_->min() != x0 || axis_t_->max() != x1)
    axis_t_->setRange(x0, x1);
  if (auto_y_ && y_lo <= y_hi) {
    // Grow at once, shrink only when the data use less than 40 % of the height (hysteresis
    // keeps the labels still).
    const double span = std::max(y_hi - y_lo, min_y_span_);
    const double current = axis_y_->max() - axis_y_->min();
    const bool outside = y_lo < axis_y_->min() || y_hi > axis_y_->max();
    if (outside || span < 0.4 * current) {
      const double mid = 0.5 * (y_lo + y_hi);
      const double half = 0.5 * span * 1.15;
      axis_y_->setRange(mid - half, mid + half);
      axis_y_->applyNiceNumbers();
    }
  }
  updateSpans(x0, x1, columns);
  updateReadout();
}

void TimeSeriesPlot::updateSpans(double x0, double x1, int columns) {
  const double merge_gap = (x1 - x0) / columns;  // closer than a pixel: one span
  for (auto& c : span_categories_) {
    QList<QPointF> upper;
    std::vector<Span> merged;
    for (const Span& s : c.spans) {
      if (s.end < x0 || s.begin > x1)
        continue;
      const Span clipped{std::max(s.begin, x0), std::min(std::max(s.end, s.begin + merge_gap), x1)};
      if (!merged.empty() && clipped.begin - merged.back().end <= merge_gap)
        merged.back().end = std::max(merged.back().end, clipped.end);
      else
        merged.push_back(clipped);
    }
    upper.append(QPointF(x0, c.band_lo));
    for (const Span& s : merged) {
      upper.append(QPointF(s.begin, c.band_lo));
      upper.append(QPointF(s.begin, c.band_hi));
      upper.append(QPointF(s.end, c.band_hi));
      upper.append(QPointF(s.end, c.band_lo));
    }
    upper.append(QPointF(x1, c.band_lo));
    c.upper->replace(upper);
    c.lower->replace(QList<QPointF>{QPointF(x0, c.band_lo), QPointF(x1, c.band_lo)});
  }
}

void TimeSeriesPlot::updateReadout() {
  if (!readout_->isVisible() || !store_ || store_->empty()) {
    readout_->setText(QStringLiteral("<span style='color:#777'>%1</span>").arg(tr("no data")));
    return;
  }
  QStringList parts;
  for (std::size_t k = 0; k < traces_.size(); ++k) {
    const float v = store_->lastValue(k);
    parts << QStringLiteral("<span style='color:%1'>■</span>&nbsp;%2&nbsp;=&nbsp;%3")
                 .arg(traces_[k].colour.name(), traces_[k].name.toHtmlEscaped(),
                      std::isfinite(v) ? QString::number(double(v), 'f', readout_decimals_)
                                       : QStringLiteral("—"));
  }
  QString text = parts.join(QStringLiteral("&nbsp;&nbsp; "));
  if (!unit_.isEmpty())
    text +=
        QStringLiteral("&nbsp;&nbsp;<span style='color:#666'>%1</span>").arg(unit_.toHtmlEscaped());
  if (!compact_)
    text += QStringLiteral("&nbsp;&nbsp;<span style='color:#888'>@ t = %1 s</span>")
                .arg(store_->lastTime(), 0, 'f', 2);
  readout_->setText(text);
}

std::optional<double> TimeSeriesPlot::plottedLastValue(int trace) const {
  if (trace < 0 || trace >= traceCount())
    return std::nullopt;
  const QLineSeries* series = traces_[static_cast<std::size_t>(trace)].series;
  if (series->count() == 0)
    return std::nullopt;
  return series->at(series->count() - 1).y();
}

int TimeSeriesPlot::plottedPointCount(int trace) const {
  if (trace < 0 || trace >= traceCount())
    return 0;
  return static_cast<int>(traces_[static_cast<std::size_t>(trace)].series->count());
}

int TimeSeriesPlot::spanCount(int category) const {
  if (category < 0 || category >= static_cast<int>(span_categories_.size()))
    return 0;
  return static_cast<int>(span_categories_[static_cast<std::size_t>(category)].spans.size());
}

bool TimeSeriesPlot::exportPng(const QString& path, QString* error) {
  redrawNow();
  return saveWidgetPng(this, path, error);
}

bool TimeSeriesPlot::exportSvg(const QString& path, QString* error) {
  redrawNow();
  return saveWidgetSvg(this, path, title_, error);
}

bool TimeSeriesPlot::exportCsv(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate)) {
    if (error)
      *error = QStringLiteral("could not write '%1': %2").arg(path, file.errorString());
    return false;
  }
  QTextStream out(&file);
  out << "t_s";
  for (const Trace& trace : traces_)
    out << ',' << trace.name;
  out << '\n';
  if (store_ && !store_->empty()) {
    const double last = store_->lastTime();
    const double t0 = window_s_ > 0.0 ? last - window_s_ : store_->firstTime();
    std::vector<double> t;
    std::vector<std::vector<float>> rows;
    store_->fullRate(t0, last, t, rows);
    for (std::size_t i = 0; i < t.size(); ++i) {
      out << QString::number(t[i], 'f', 6);
      for (float v : rows[i])
        out << ',' << QString::number(double(v), 'g', 9);
      out << '\n';
    }
  }
  out.flush();
  if (file.error() != QFileDevice::NoError) {
    if (error)
      *error = QStringLiteral("writing '%1' failed: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

void TimeSeriesPlot::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* pause = menu.addAction(paused_ ? tr("Resume plotting") : tr("Pause plotting"));
  QAction* exporter = menu.addAction(tr("Export as PNG / SVG / CSV…"));
  QAction* chosen = menu.exec(event->globalPos());
  if (chosen == pause)
    setPaused(!paused_);
  else if (chosen == exporter)
    runExportDialog(
        this, *this,
        title_.simplified().replace(QLatin1Char(' '), QLatin1Char('_')) + QStringLiteral(".png"));
}

}  // namespace sins::ui::plot
