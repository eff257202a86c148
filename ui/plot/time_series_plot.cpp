#include "ui/plot/time_series_plot.hpp"

#include <QApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPolygonF>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sins::ui::plot {
namespace {

QFont readoutFont(bool compact) {
  QFont f = QApplication::font();
  f.setFamily(QStringLiteral("DejaVu Sans Mono"));
  f.setPointSizeF(compact ? 7.5 : 8.5);
  return f;
}

constexpr int kMark = 8;  // the colour square before a readout item, pixels

}  // namespace

TimeSeriesPlot::TimeSeriesPlot(const QString& title, const QString& y_title, const QString& unit,
                               QWidget* parent, TimeSeriesStoreCapacity capacity)
    : PlotWidget(title, parent), title_(title), unit_(unit), capacity_(capacity) {
  frame_.setTitle(title);
  frame_.setAxisTitles(tr("t [s]"), y_title);
  frame_.setXTicks(niceTicks(0.0, window_s_, frame_.targetTickCount()));
  frame_.setYTicks(niceTicks(y_lo_, y_hi_, frame_.targetTickCount()));
  setMinimumSize(220, 140);
}

TimeSeriesPlot::~TimeSeriesPlot() = default;

int TimeSeriesPlot::addTrace(const QString& name, const QColor& colour) {
  Q_ASSERT(!store_);
  traces_.push_back({name, colour, {}});
  return static_cast<int>(traces_.size()) - 1;
}

int TimeSeriesPlot::addSpanCategory(const QString& name, const QColor& colour, double band_lo,
                                    double band_hi) {
  SpanCategory category;
  category.name = name;
  category.colour = colour;
  category.colour.setAlpha(70);
  category.band_lo = band_lo;
  category.band_hi = band_hi;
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
    markDirty();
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
    markDirty();
  } else if (c.open) {
    c.spans.back().end = std::max(c.spans.back().end, t_s);
    c.open = false;
    markDirty();
  }
}

void TimeSeriesPlot::clear() {
  if (store_)
    store_->clear();
  for (auto& c : span_categories_) {
    c.spans.clear();
    c.open = false;
  }
  redrawNow();
}

void TimeSeriesPlot::setTimeWindow(double seconds) {
  window_s_ = std::max(0.0, seconds);
  markDirty();
}

void TimeSeriesPlot::setPaused(bool paused) {
  frame_.setTitle(paused ? title_ + tr("  (paused)") : title_);
  PlotWidget::setPaused(paused);
}

void TimeSeriesPlot::setYRange(double lo, double hi) {
  auto_y_ = false;
  y_lo_ = lo;
  y_hi_ = hi;
  frame_.setYTicks(niceTicks(lo, hi, frame_.targetTickCount()));
  markDirty();
}

void TimeSeriesPlot::setAutoYRange(double min_span) {
  auto_y_ = true;
  min_y_span_ = min_span;
  markDirty();
}

void TimeSeriesPlot::setReadoutVisible(bool visible) {
  readout_visible_ = visible;
  markDirty();
}

void TimeSeriesPlot::setLegendVisible(bool visible) {
  legend_visible_ = visible;
  markDirty();
}

void TimeSeriesPlot::setCompact(bool compact) {
  compact_ = compact;
  frame_.setCompact(compact);
  frame_.setYTicks(niceTicks(y_lo_, y_hi_, frame_.targetTickCount()));
  setMinimumSize(compact ? 120 : 220, compact ? 90 : 140);
  markDirty();
}

void TimeSeriesPlot::resizeEvent(QResizeEvent* event) {
  PlotWidget::resizeEvent(event);
  readout_width_ = -1;
  markDirty();  // another width: other pixel columns
}

void TimeSeriesPlot::updateTimeRange(double& x0, double& x1) const {
  const bool has_data = store_ && !store_->empty();
  const double first = has_data ? store_->firstTime() : 0.0;
  const double last = has_data ? store_->lastTime() : 0.0;
  // The time axis moves in steps (a twentieth of the window, or +25 % for the whole session), so
  // the static layer (grid and labels) is re-rendered a few times a second, not every frame.
  if (window_s_ > 0.0) {
    const double step = window_s_ / 20.0;
    x1 = std::max(first + window_s_, std::ceil(last / step) * step);
    x0 = x1 - window_s_;
  } else {
    x0 = first;
    x1 = frame_.xTicks().hi;
    if (!(x1 >= last) || frame_.xTicks().lo != first ||
        x1 > first + 2.0 * std::max(1.0, last - first))
      x1 = first + 1.25 * std::max(1.0, last - first);
  }
}

void TimeSeriesPlot::updateData() {
  const bool has_data = store_ && !store_->empty();
  double x0 = 0.0, x1 = 1.0;
  updateTimeRange(x0, x1);
  const int columns = std::max(50, columns_);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < traces_.size(); ++k) {
    Trace& trace = traces_[k];
    trace.points.clear();
    if (!has_data)
      continue;
    trace.points = store_->extract(k, x0, x1, columns);
    for (const PlotPoint& p : trace.points) {
      lo = std::min(lo, p.v);
      hi = std::max(hi, p.v);
    }
  }
  frame_.setXTicks(niceTicks(x0, x1, frame_.targetTickCount()));
  if (auto_y_ && lo <= hi) {
    // Grow at once, shrink only when the data use less than 40 % of the height (hysteresis
    // keeps the labels still).
    const double span = std::max(hi - lo, min_y_span_);
    const double current = y_hi_ - y_lo_;
    if (lo < y_lo_ || hi > y_hi_ || span < 0.4 * current || current < min_y_span_) {
      const double mid = 0.5 * (lo + hi);
      const double half = 0.5 * span * 1.15;
      const AxisTicks ticks = niceRange(mid - half, mid + half, frame_.targetTickCount());
      y_lo_ = ticks.lo;
      y_hi_ = ticks.hi;
      frame_.setYTicks(ticks);
    }
  }
  updateSpans(x0, x1, columns);

  // The readout: last value of each trace (or only the names: a legend), unit, time.
  readout_.clear();
  readout_width_ = -1;
  if (!readout_visible_ && !legend_visible_)
    return;
  if (readout_visible_ && !has_data) {
    readout_.push_back({QColor(0x77, 0x77, 0x77), tr("no data"), {}});
    return;
  }
  for (std::size_t k = 0; k < traces_.size(); ++k) {
    QString text = traces_[k].name;
    if (readout_visible_) {
      const float v = store_->lastValue(k);
      text += QStringLiteral(" = ") + (std::isfinite(v)
                                           ? QString::number(double(v), 'f', readout_decimals_)
                                           : QStringLiteral("—"));
    }
    readout_.push_back({traces_[k].colour, text, {}});
  }
  if (readout_visible_ && !unit_.isEmpty())
    readout_.push_back({QColor(), unit_, {}});
  if (readout_visible_ && !compact_)
    readout_.push_back(
        {QColor(), QStringLiteral("@ t = %1 s").arg(store_->lastTime(), 0, 'f', 2), {}});
}

void TimeSeriesPlot::updateSpans(double x0, double x1, int columns) {
  const double merge_gap = (x1 - x0) / columns;  // closer than a pixel: one span
  for (auto& c : span_categories_) {
    c.drawn.clear();
    for (const Span& s : c.spans) {
      if (s.end < x0 || s.begin > x1)
        continue;
      const Span clipped{std::max(s.begin, x0), std::min(std::max(s.end, s.begin + merge_gap), x1)};
      if (!c.drawn.empty() && clipped.begin - c.drawn.back().end <= merge_gap)
        c.drawn.back().end = std::max(c.drawn.back().end, clipped.end);
      else
        c.drawn.push_back(clipped);
    }
  }
}

int TimeSeriesPlot::layoutReadout(int width) {
  if (readout_.empty()) {
    readout_lines_ = 0;
    return 0;
  }
  if (width == readout_width_)
    return readout_height_;
  // Items flow onto more lines when the dock is narrow, so nothing is cut off.
  const QFontMetrics fm(readoutFont(compact_));
  const int gap = fm.horizontalAdvance(QStringLiteral("  "));
  const int line = fm.height();
  int x = 6, y = 0;
  for (ReadoutItem& item : readout_) {
    const int w = (item.colour.isValid() ? kMark + 4 : 0) + fm.horizontalAdvance(item.text);
    if (x > 6 && x + w > width - 4) {
      x = 6;
      y += line;
    }
    item.at = QPoint(x, y);
    x += w + gap;
  }
  readout_width_ = width;
  readout_height_ = y + line + 1;
  readout_lines_ = y / line + 1;
  return readout_height_;
}

void TimeSeriesPlot::paintReadout(QPainter& painter, const QRect& rect) const {
  if (readout_.empty())
    return;
  const QFont font = readoutFont(compact_);
  const QFontMetrics fm(font);
  painter.setFont(font);
  const int top = rect.top() + frame_.titleHeight();
  for (const ReadoutItem& item : readout_) {
    int x = rect.left() + item.at.x();
    const int y = top + item.at.y();
    if (item.colour.isValid()) {
      painter.fillRect(QRect(x, y + (fm.height() - kMark) / 2, kMark, kMark), item.colour);
      x += kMark + 4;
      painter.setPen(QColor(0x20, 0x20, 0x20));
    } else {
      painter.setPen(QColor(0x70, 0x70, 0x70));
    }
    painter.drawText(QPoint(x, y + fm.ascent()), item.text);
  }
}

void TimeSeriesPlot::paintPlot(QPainter& painter, const QRect& rect, bool for_export) {
  const int readout_h = layoutReadout(rect.width());
  frame_.paint(painter, rect, readout_h, !for_export);
  const QRectF area = frame_.plotArea(rect, readout_h);
  columns_ = std::max(50, static_cast<int>(area.width()));
  painter.save();
  painter.setClipRect(area);
  for (const SpanCategory& c : span_categories_) {
    const double top = area.bottom() - c.band_hi * area.height();
    const double bottom = area.bottom() - c.band_lo * area.height();
    for (const Span& s : c.drawn) {
      const double l = frame_.map(area, s.begin, 0.0).x();
      const double r = frame_.map(area, s.end, 0.0).x();
      painter.fillRect(QRectF(QPointF(l, top), QPointF(std::max(r, l + 1.0), bottom)), c.colour);
    }
  }
  QPolygonF line;
  for (const Trace& trace : traces_) {
    if (trace.points.empty() || trace.colour.alpha() == 0)
      continue;
    line.resize(static_cast<qsizetype>(trace.points.size()));
    for (std::size_t i = 0; i < trace.points.size(); ++i)
      line[static_cast<qsizetype>(i)] = frame_.map(area, trace.points[i].t, trace.points[i].v);
    // On screen a one-pixel cosmetic pen (the raster engine's fast line path, several times
    // cheaper than a stroked 1.4 px line); a vector export gets the wider line.
    painter.setPen(QPen(trace.colour, for_export ? 1.4 : 0.0));
    painter.drawPolyline(line);
  }
  painter.restore();
  paintReadout(painter, rect);
}

QString TimeSeriesPlot::readoutText() const {
  QStringList parts;
  for (const ReadoutItem& item : readout_)
    parts << item.text;
  return parts.join(QStringLiteral("  "));
}

std::optional<double> TimeSeriesPlot::plottedLastValue(int trace) const {
  if (trace < 0 || trace >= traceCount())
    return std::nullopt;
  const auto& points = traces_[static_cast<std::size_t>(trace)].points;
  if (points.empty())
    return std::nullopt;
  return points.back().v;
}

int TimeSeriesPlot::plottedPointCount(int trace) const {
  if (trace < 0 || trace >= traceCount())
    return 0;
  return static_cast<int>(traces_[static_cast<std::size_t>(trace)].points.size());
}

const std::vector<PlotPoint>& TimeSeriesPlot::plottedPoints(int trace) const {
  static const std::vector<PlotPoint> kNone;
  if (trace < 0 || trace >= traceCount())
    return kNone;
  return traces_[static_cast<std::size_t>(trace)].points;
}

int TimeSeriesPlot::spanCount(int category) const {
  if (category < 0 || category >= static_cast<int>(span_categories_.size()))
    return 0;
  return static_cast<int>(span_categories_[static_cast<std::size_t>(category)].spans.size());
}

bool TimeSeriesPlot::exportCsv(const QString& path, QString* error) {
  QStringList columns{QStringLiteral("t_s")};
  for (const Trace& trace : traces_)
    columns << trace.name;
  return saveCsv(
      path, columns,
      [this](QTextStream& out) {
        if (!store_ || store_->empty())
          return;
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
      },
      error);
}

}  // namespace sins::ui::plot
