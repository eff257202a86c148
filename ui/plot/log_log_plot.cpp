#include "ui/plot/log_log_plot.hpp"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sins::ui {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (v > 0.0 && std::isfinite(v)) {
      lo = std::min(lo, std::log10(v));
      hi = std::max(hi, std::log10(v));
    }
  }
  bool valid() const { return lo <= hi; }
};

QString decadeLabel(int e) {
  if (e >= -2 && e <= 3)
    return QString::number(std::pow(10.0, e), 'g', 6);
  return QStringLiteral("1e%1").arg(e);
}

}  // namespace

LogLogPlot::LogLogPlot(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 220);
  setBackgroundRole(QPalette::Base);
  setAutoFillBackground(true);
}

void LogLogPlot::setTitle(const QString& title) {
  title_ = title;
  update();
}

void LogLogPlot::setAxisLabels(const QString& x_label, const QString& y_label) {
  x_label_ = x_label;
  y_label_ = y_label;
  update();
}

void LogLogPlot::setCurves(std::vector<LogLogCurve> curves) {
  curves_ = std::move(curves);
  update();
}

void LogLogPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm = p.fontMetrics();
  const QRectF plot = QRectF(rect()).adjusted(fm.horizontalAdvance(QStringLiteral("1e-10")) + 24,
                                              fm.height() * 2.0, -12, -fm.height() * 2.5);
  p.drawText(QRectF(0, 0, width(), fm.height() * 1.6), Qt::AlignCenter, title_);
  Range xr, yr;
  for (const LogLogCurve& c : curves_) {
    if (c.dashed)
      continue;  // reference lines follow the data's range
    for (double v : c.x)
      xr.add(v);
    for (double v : c.y_low.empty() ? c.y : c.y_low)
      yr.add(v);
    for (double v : c.y_high.empty() ? c.y : c.y_high)
      yr.add(v);
  }
  p.setPen(palette().color(QPalette::Text));
  if (!xr.valid() || !yr.valid()) {
    p.drawRect(plot);
    p.drawText(plot, Qt::AlignCenter, tr("no data yet"));
    return;
  }
  const double x0 = std::floor(xr.lo), x1 = std::max(std::ceil(xr.hi), x0 + 1.0);
  const double y0 = std::floor(yr.lo), y1 = std::max(std::ceil(yr.hi), y0 + 1.0);
  auto map = [&](double x, double y) {
    return QPointF(plot.left() + (std::log10(x) - x0) / (x1 - x0) * plot.width(),
                   plot.bottom() - (std::log10(y) - y0) / (y1 - y0) * plot.height());
  };
  // Decade grid and labels.
  const QColor grid = palette().color(QPalette::Mid);
  for (int e = int(x0); e <= int(x1); ++e) {
    const double px = map(std::pow(10.0, e), std::pow(10.0, y0)).x();
    p.setPen(QPen(grid, 0.5, Qt::DotLine));
    p.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(px - 40, plot.bottom() + 2, 80, fm.height()), Qt::AlignHCenter,
               decadeLabel(e));
  }
  for (int e = int(y0); e <= int(y1); ++e) {
    const double py = map(std::pow(10.0, x0), std::pow(10.0, e)).y();
    p.setPen(QPen(grid, 0.5, Qt::DotLine));
    p.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(0, py - fm.height() / 2.0, plot.left() - 4, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, decadeLabel(e));
  }
  p.drawRect(plot);
  p.drawText(QRectF(plot.left(), plot.bottom() + fm.height(), plot.width(), fm.height() * 1.4),
             Qt::AlignCenter, x_label_);
  p.save();
  p.translate(10, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -fm.height() / 2.0 - 4, plot.height(), fm.height()),
             Qt::AlignCenter, y_label_);
  p.restore();

  p.setClipRect(plot);
  int legend_row = 0;
  for (const LogLogCurve& c : curves_) {
    const std::size_t n = std::min(c.x.size(), c.y.size());
    if (!c.y_low.empty() && c.y_low.size() == n && c.y_high.size() == n) {
      QPainterPath band;
      bool started = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (!(c.x[i] > 0 && c.y_high[i] > 0))
          continue;
        const QPointF q = map(c.x[i], c.y_high[i]);
        started ? band.lineTo(q) : band.moveTo(q);
        started = true;
      }
      for (std::size_t i = n; i-- > 0;) {
        if (c.x[i] > 0 && c.y_low[i] > 0)
          band.lineTo(map(c.x[i], c.y_low[i]));
      }
      QColor fill = c.colour;
      fill.setAlpha(45);
      p.fillPath(band, fill);
    }
    QPainterPath line;
    bool started = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(c.x[i] > 0 && c.y[i] > 0))
        continue;
      const QPointF q = map(c.x[i], c.y[i]);
      started ? line.lineTo(q) : line.moveTo(q);
      started = true;
    }
    p.setPen(QPen(c.colour, c.dashed ? 1.0 : 1.6, c.dashed ? Qt::DashLine : Qt::SolidLine));
    p.drawPath(line);
    if (!c.dashed && !c.name.isEmpty()) {
      const QPointF at(plot.right() - 70, plot.top() + 8 + fm.height() * legend_row++);
      p.drawLine(at, at + QPointF(16, 0));
      p.drawText(at + QPointF(20, fm.ascent() / 2.0 - 1), c.name);
    }
  }
}

}  // namespace sins::ui
