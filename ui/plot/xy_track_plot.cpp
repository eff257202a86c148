#include "ui/plot/xy_track_plot.hpp"

#include <QApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPolygonF>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace sins::ui::plot {
namespace {

const QColor kTrack(0x1f, 0x4e, 0x9a);
const QColor kStart(0x2e, 0x9d, 0x3a);
const QColor kCurrent(0xd6, 0x2a, 0x2a);

QFont readoutFont() {
  QFont f = QApplication::font();
  f.setFamily(QStringLiteral("DejaVu Sans Mono"));
  f.setPointSizeF(8.5);
  return f;
}

}  // namespace

XYTrackPlot::XYTrackPlot(const QString& title, const QString& x_title, const QString& y_title,
                         QWidget* parent)
    : PlotWidget(title, parent) {
  points_.reserve(kCapacity);
  frame_.setTitle(title);
  frame_.setAxisTitles(x_title, y_title);
  frame_.setXTicks(niceTicks(-1.0, 1.0, frame_.targetTickCount()));
  frame_.setYTicks(niceTicks(-1.0, 1.0, frame_.targetTickCount()));
  readout_ = tr("no data");
  setMinimumSize(220, 200);
}

XYTrackPlot::~XYTrackPlot() = default;

void XYTrackPlot::appendPoint(double x_m, double y_m) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m))
    return;
  const QPointF p(x_m, y_m);
  if (!points_.empty()) {
    const QPointF d = p - points_.back();
    if (std::hypot(d.x(), d.y()) < kMinStep_m)
      return;
  }
  if (points_.size() >= kCapacity) {
    // Keep every other point: index 0 (start) stays, the shape coarsens uniformly.
    std::size_t w = 0;
    for (std::size_t r = 0; r < points_.size(); r += 2)
      points_[w++] = points_[r];
    points_.resize(w);
  }
  points_.push_back(p);
  markDirty();
}

void XYTrackPlot::clear() {
  points_.clear();
  redrawNow();
}

void XYTrackPlot::resizeEvent(QResizeEvent* event) {
  PlotWidget::resizeEvent(event);
  markDirty();
}

void XYTrackPlot::updateData() {
  x_lo_ = -0.5, x_hi_ = 0.5, y_lo_ = -0.5, y_hi_ = 0.5;
  if (!points_.empty()) {
    x_lo_ = x_hi_ = points_.front().x();
    y_lo_ = y_hi_ = points_.front().y();
    for (const QPointF& p : points_) {
      x_lo_ = std::min(x_lo_, p.x());
      x_hi_ = std::max(x_hi_, p.x());
      y_lo_ = std::min(y_lo_, p.y());
      y_hi_ = std::max(y_hi_, p.y());
    }
  }
  if (points_.empty()) {
    readout_ = tr("no data");
  } else {
    const QPointF d = points_.back() - points_.front();
    readout_ = tr("X = %1 m   Y = %2 m   distance from start = %3 m")
                   .arg(points_.back().x(), 0, 'f', 3)
                   .arg(points_.back().y(), 0, 'f', 3)
                   .arg(std::hypot(d.x(), d.y()), 0, 'f', 3);
  }
}

int XYTrackPlot::readoutHeight(int width) const {
  // Wraps in a narrow dock rather than being cut off.
  return QFontMetrics(readoutFont())
             .boundingRect(QRect(0, 0, std::max(40, width - 8), 1000), Qt::TextWordWrap, readout_)
             .height() +
         1;
}

QRectF XYTrackPlot::fitRanges(const QRect& rect) {
  const int top = readoutHeight(rect.width());
  const double span_x = std::max(1.0, x_hi_ - x_lo_) * 1.15;
  const double span_y = std::max(1.0, y_hi_ - y_lo_) * 1.15;
  const double cx = 0.5 * (x_lo_ + x_hi_), cy = 0.5 * (y_lo_ + y_hi_);
  QRectF area = frame_.plotArea(rect, top);
  // Twice: the y labels' width (hence the area) depends on the range.
  for (int pass = 0; pass < 2; ++pass) {
    const double w_px = std::max(10.0, area.width());
    const double h_px = std::max(10.0, area.height());
    const double m_per_px = std::max(span_x / w_px, span_y / h_px);
    const double hx = 0.5 * m_per_px * w_px, hy = 0.5 * m_per_px * h_px;
    AxisTicks x = niceTicks(cx - hx, cx + hx, frame_.targetTickCount());
    AxisTicks y = niceTicks(cy - hy, cy + hy, frame_.targetTickCount());
    frame_.setXTicks(x);
    frame_.setYTicks(y);
    area = frame_.plotArea(rect, top);
  }
  return area;
}

void XYTrackPlot::paintPlot(QPainter& painter, const QRect& rect, bool for_export) {
  area_ = fitRanges(rect);
  const int top = readoutHeight(rect.width());
  frame_.paint(painter, rect, top, !for_export);
  const QRectF& area = area_;

  painter.save();
  painter.setClipRect(area);
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPolygonF line;
  line.reserve(static_cast<qsizetype>(std::min<std::size_t>(points_.size(), 8192)));
  for (const QPointF& p : points_) {
    const QPointF px = frame_.map(area, p.x(), p.y());
    if (line.isEmpty() || std::abs(px.x() - line.back().x()) >= 0.7 ||
        std::abs(px.y() - line.back().y()) >= 0.7)
      line.append(px);
  }
  if (!points_.empty() && line.back() != frame_.map(area, points_.back().x(), points_.back().y()))
    line.append(frame_.map(area, points_.back().x(), points_.back().y()));
  drawn_points_ = static_cast<int>(line.size());
  painter.setPen(QPen(kTrack, 1.6));
  painter.drawPolyline(line);
  if (!points_.empty()) {
    const QPointF start = frame_.map(area, points_.front().x(), points_.front().y());
    painter.fillRect(QRectF(start - QPointF(5, 5), QSizeF(10, 10)), kStart);
    painter.setPen(QPen(Qt::white, 1.5));
    painter.setBrush(kCurrent);
    painter.drawEllipse(line.back(), 5.5, 5.5);
  }
  painter.restore();

  // Scale bar: a clean length near a fifth of the plot width, bottom right.
  const double m_per_px = metresPerPixelX();
  scale_bar_m_ = niceStep(0.2 * area.width() * m_per_px);
  const double bar_px = scale_bar_m_ / m_per_px;
  const QPointF end(area.right() - 10, area.bottom() - 10);
  painter.setPen(QPen(QColor(0x30, 0x30, 0x30), 2));
  painter.drawLine(end - QPointF(bar_px, 0), end);
  painter.drawLine(end - QPointF(bar_px, 4), end - QPointF(bar_px, -4));
  painter.drawLine(end - QPointF(0, 4), end + QPointF(0, 4));
  painter.setFont(frame_.labelFont());
  painter.drawText(QRectF(end.x() - bar_px, end.y() - 20, bar_px, 14), Qt::AlignCenter,
                   tickLabel(scale_bar_m_, scale_bar_m_) + QStringLiteral(" m"));

  painter.setFont(readoutFont());
  painter.setPen(QColor(0x20, 0x20, 0x20));
  painter.drawText(QRect(rect.left() + 6, rect.top() + frame_.titleHeight(), rect.width() - 8, top),
                   Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, readout_);
}

double XYTrackPlot::metresPerPixelX() const {
  return (frame_.xTicks().hi - frame_.xTicks().lo) / std::max(1.0, area_.width());
}

double XYTrackPlot::metresPerPixelY() const {
  return (frame_.yTicks().hi - frame_.yTicks().lo) / std::max(1.0, area_.height());
}

bool XYTrackPlot::exportCsv(const QString& path, QString* error) {
  return saveCsv(
      path, {QStringLiteral("x_m"), QStringLiteral("y_m")},
      [this](QTextStream& out) {
        for (const QPointF& p : points_)
          out << QString::number(p.x(), 'g', 9) << ',' << QString::number(p.y(), 'g', 9) << '\n';
      },
      error);
}

}  // namespace sins::ui::plot
