#include "ui/plot/plot_frame.hpp"

#include <QApplication>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace sins::ui::plot {
namespace {

const QColor kBackground(0xff, 0xff, 0xff);
const QColor kGrid(0xd0, 0xd4, 0xda);
const QColor kMinorGrid(0xec, 0xee, 0xf1);
const QColor kFrame(0x9a, 0xa0, 0xa8);
const QColor kText(0x30, 0x34, 0x3a);
constexpr int kPad = 4;

bool sameTicks(const AxisTicks& a, const AxisTicks& b) {
  return a.lo == b.lo && a.hi == b.hi && a.step == b.step;
}

}  // namespace

void PlotFrame::setTitle(const QString& title) {
  if (title != title_) {
    title_ = title;
    cache_valid_ = false;
  }
}

void PlotFrame::setAxisTitles(const QString& x_title, const QString& y_title) {
  x_title_ = x_title;
  y_title_ = y_title;
  cache_valid_ = false;
}

void PlotFrame::setCompact(bool compact) {
  compact_ = compact;
  cache_valid_ = false;
}

void PlotFrame::setXTicks(const AxisTicks& ticks) {
  if (!sameTicks(ticks, x_))
    cache_valid_ = false;
  x_ = ticks;
}

void PlotFrame::setYTicks(const AxisTicks& ticks) {
  if (!sameTicks(ticks, y_))
    cache_valid_ = false;
  y_ = ticks;
}

QFont PlotFrame::titleFont() const {
  QFont f = QApplication::font();
  f.setPointSizeF(compact_ ? 8.0 : 9.5);
  f.setBold(true);
  return f;
}

QFont PlotFrame::labelFont() const {
  QFont f = QApplication::font();
  f.setPointSizeF(compact_ ? 7.0 : 8.0);
  return f;
}

int PlotFrame::titleHeight() const {
  return QFontMetrics(titleFont()).height() + 2;
}

QRectF PlotFrame::plotArea(const QRect& rect, int top_px) const {
  const QFontMetrics labels(labelFont());
  int label_w = 0;
  for (double v : y_.values)
    label_w = std::max(label_w, labels.horizontalAdvance(tickLabel(v, y_.step)));
  const int y_title_w = compact_ || y_title_.isEmpty() ? 0 : labels.height() + 2;
  const int left = rect.left() + kPad + y_title_w + label_w + kPad;
  const int top = rect.top() + titleHeight() + top_px + labels.height() / 2 + 1;
  const int right = rect.right() - (compact_ ? 3 : labels.horizontalAdvance(QStringLiteral("00")));
  int bottom = rect.bottom() - kPad;
  if (!compact_)
    bottom -= 2 * labels.height() + 2;  // tick labels + axis title
  return QRectF(QPointF(left, top),
                QPointF(std::max(left + 10, right), std::max(top + 10, bottom)));
}

QPointF PlotFrame::map(const QRectF& area, double x, double y) const {
  const double sx = area.width() / std::max(1e-300, x_.hi - x_.lo);
  const double sy = area.height() / std::max(1e-300, y_.hi - y_.lo);
  return {area.left() + (x - x_.lo) * sx, area.bottom() - (y - y_.lo) * sy};
}

void PlotFrame::paint(QPainter& painter, const QRect& rect, int top_px, bool use_cache) {
  if (!use_cache) {
    render(painter, rect, top_px);
    return;
  }
  const qreal dpr = painter.device()->devicePixelRatioF();
  if (!cache_valid_ || cache_size_ != rect.size() || cache_top_ != top_px ||
      cache_.devicePixelRatioF() != dpr) {
    cache_ = QPixmap(rect.size() * dpr);
    cache_.setDevicePixelRatio(dpr);
    QPainter p(&cache_);
    render(p, QRect(QPoint(0, 0), rect.size()), top_px);
    cache_valid_ = true;
    cache_size_ = rect.size();
    cache_top_ = top_px;
    ++cache_renders_;
  }
  painter.drawPixmap(rect.topLeft(), cache_);
}

void PlotFrame::render(QPainter& p, const QRect& rect, int top_px) const {
  p.fillRect(rect, kBackground);
  const QRectF area = plotArea(rect, top_px);
  const QFontMetrics labels(labelFont());

  // Title, centred.
  p.setPen(kText);
  p.setFont(titleFont());
  p.drawText(QRect(rect.left(), rect.top() + 1, rect.width(), titleHeight()), Qt::AlignCenter,
             title_);

  // Grid: minor lines halfway between majors (not in compact plots), then the majors.
  const auto gridX = [&](double x) { return map(area, x, y_.lo).x(); };
  const auto gridY = [&](double y) { return map(area, x_.lo, y).y(); };
  if (!compact_) {
    p.setPen(QPen(kMinorGrid, 0));
    for (double v : x_.values)
      for (double m : {v - 0.5 * x_.step, v + 0.5 * x_.step})
        if (m > x_.lo && m < x_.hi)
          p.drawLine(QPointF(gridX(m), area.top()), QPointF(gridX(m), area.bottom()));
    for (double v : y_.values)
      for (double m : {v - 0.5 * y_.step, v + 0.5 * y_.step})
        if (m > y_.lo && m < y_.hi)
          p.drawLine(QPointF(area.left(), gridY(m)), QPointF(area.right(), gridY(m)));
  }
  p.setPen(QPen(kGrid, 0));
  for (double v : x_.values)
    p.drawLine(QPointF(gridX(v), area.top()), QPointF(gridX(v), area.bottom()));
  for (double v : y_.values)
    p.drawLine(QPointF(area.left(), gridY(v)), QPointF(area.right(), gridY(v)));
  p.setPen(QPen(kFrame, 0));
  p.drawRect(area);

  // Tick labels and axis titles.
  p.setFont(labelFont());
  p.setPen(kText);
  const int lh = labels.height();
  for (double v : y_.values) {
    const QString text = tickLabel(v, y_.step);
    const int w = labels.horizontalAdvance(text);
    p.drawText(QPointF(area.left() - kPad - w, gridY(v) + labels.ascent() / 2.0 - 1), text);
  }
  if (!compact_) {
    for (double v : x_.values) {
      const QString text = tickLabel(v, x_.step);
      const int w = labels.horizontalAdvance(text);
      p.drawText(QPointF(gridX(v) - w / 2.0, area.bottom() + 2 + labels.ascent()), text);
    }
    p.drawText(QRectF(area.left(), area.bottom() + 2 + lh, area.width(), lh), Qt::AlignCenter,
               x_title_);
    if (!y_title_.isEmpty()) {
      p.save();
      p.translate(rect.left() + kPad + lh / 2.0, area.center().y());
      p.rotate(-90);
      p.drawText(QRectF(-area.height() / 2.0, -lh / 2.0, area.height(), lh), Qt::AlignCenter,
                 y_title_);
      p.restore();
    }
  }
}

}  // namespace sins::ui::plot
