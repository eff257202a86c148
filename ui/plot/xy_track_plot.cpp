#include "ui/plot/xy_track_plot.hpp"

#include <QChart>
#include <QChartView>
#include <QContextMenuEvent>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QMenu>
#include <QScatterSeries>
#include <QTextStream>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "ui/plot/chart_style.hpp"

namespace sins::ui::plot {

XYTrackPlot::XYTrackPlot(const QString& title, const QString& x_title, const QString& y_title,
                         QWidget* parent)
    : QWidget(parent), title_(title) {
  points_.reserve(kCapacity);
  chart_ = new QChart();
  styleChart(chart_, title);
  axis_x_ = new QValueAxis(chart_);
  axis_y_ = new QValueAxis(chart_);
  styleAxis(axis_x_, x_title);
  styleAxis(axis_y_, y_title);
  chart_->addAxis(axis_x_, Qt::AlignBottom);
  chart_->addAxis(axis_y_, Qt::AlignLeft);

  track_ = new QLineSeries(chart_);
  track_->setName(tr("track"));
  QPen pen(QColor(0x1f, 0x4e, 0x9a));
  pen.setWidthF(1.6);
  track_->setPen(pen);
  start_ = new QScatterSeries(chart_);
  start_->setName(tr("start"));
  start_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  start_->setMarkerSize(10);
  start_->setColor(QColor(0x2e, 0x9d, 0x3a));
  current_ = new QScatterSeries(chart_);
  current_->setName(tr("current"));
  current_->setMarkerSize(11);
  current_->setColor(QColor(0xd6, 0x2a, 0x2a));
  for (auto* series : std::initializer_list<QXYSeries*>{track_, start_, current_}) {
    chart_->addSeries(series);
    series->attachAxis(axis_x_);
    series->attachAxis(axis_y_);
  }
  axis_x_->setRange(-1, 1);
  axis_y_->setRange(-1, 1);

  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing, true);
  readout_ = new QLabel(tr("no data"), this);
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
  setMinimumSize(220, 200);

  // Axis labels change the plot area; redraw then so the scale stays equal on both axes.
  connect(chart_, &QChart::plotAreaChanged, this, [this] { dirty_ = true; });
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, &XYTrackPlot::onTimer);
  timer_.start();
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
  dirty_ = true;
}

void XYTrackPlot::clear() {
  points_.clear();
  dirty_ = true;
  redrawNow();
}

void XYTrackPlot::onTimer() {
  if (dirty_ && !paused_ && isVisible())
    redrawNow();
}

void XYTrackPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  dirty_ = true;
}

void XYTrackPlot::redrawNow() {
  dirty_ = false;
  ++redraw_count_;
  QList<QPointF> list(points_.begin(), points_.end());
  track_->replace(list);
  start_->replace(points_.empty() ? QList<QPointF>{} : QList<QPointF>{points_.front()});
  current_->replace(points_.empty() ? QList<QPointF>{} : QList<QPointF>{points_.back()});

  double x_lo = -0.5, x_hi = 0.5, y_lo = -0.5, y_hi = 0.5;
  if (!points_.empty()) {
    x_lo = x_hi = points_.front().x();
    y_lo = y_hi = points_.front().y();
    for (const QPointF& p : points_) {
      x_lo = std::min(x_lo, p.x());
      x_hi = std::max(x_hi, p.x());
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
  }
  // Equal scale: the same metres per pixel on both axes, at least 1 m visible.
  const QRectF area = chart_->plotArea();
  const double w_px = std::max(10.0, area.width());
  const double h_px = std::max(10.0, area.height());
  const double span_x = std::max(1.0, x_hi - x_lo) * 1.15;
  const double span_y = std::max(1.0, y_hi - y_lo) * 1.15;
  const double m_per_px = std::max(span_x / w_px, span_y / h_px);
  const double cx = 0.5 * (x_lo + x_hi), cy = 0.5 * (y_lo + y_hi);
  axis_x_->setRange(cx - 0.5 * m_per_px * w_px, cx + 0.5 * m_per_px * w_px);
  axis_y_->setRange(cy - 0.5 * m_per_px * h_px, cy + 0.5 * m_per_px * h_px);

  if (points_.empty()) {
    readout_->setText(tr("no data"));
  } else {
    const QPointF d = points_.back() - points_.front();
    readout_->setText(tr("X = %1 m   Y = %2 m   distance from start = %3 m")
                          .arg(points_.back().x(), 0, 'f', 3)
                          .arg(points_.back().y(), 0, 'f', 3)
                          .arg(std::hypot(d.x(), d.y()), 0, 'f', 3));
  }
}

double XYTrackPlot::metresPerPixelX() const {
  return (axis_x_->max() - axis_x_->min()) / std::max(1.0, chart_->plotArea().width());
}

double XYTrackPlot::metresPerPixelY() const {
  return (axis_y_->max() - axis_y_->min()) / std::max(1.0, chart_->plotArea().height());
}

bool XYTrackPlot::exportPng(const QString& path, QString* error) {
  redrawNow();
  return saveWidgetPng(this, path, error);
}

bool XYTrackPlot::exportSvg(const QString& path, QString* error) {
  redrawNow();
  return saveWidgetSvg(this, path, title_, error);
}

bool XYTrackPlot::exportCsv(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate)) {
    if (error)
      *error = QStringLiteral("could not write '%1': %2").arg(path, file.errorString());
    return false;
  }
  QTextStream out(&file);
  out << "x_m,y_m\n";
  for (const QPointF& p : points_)
    out << QString::number(p.x(), 'g', 9) << ',' << QString::number(p.y(), 'g', 9) << '\n';
  return true;
}

void XYTrackPlot::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* exporter = menu.addAction(tr("Export as PNG / SVG / CSV…"));
  if (menu.exec(event->globalPos()) == exporter)
    runExportDialog(this, *this, QStringLiteral("track.png"));
}

}  // namespace sins::ui::plot
