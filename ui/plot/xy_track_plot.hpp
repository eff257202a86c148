#pragma once
// Top view of a track (X-Y in metres) with start and current markers, drawn at equal scale on
// both axes so distances and angles look true. Part of the plotting adapter (Qt Charts).
//
// Memory is bounded: at most kCapacity points are kept; when full, every other point is dropped
// (the start and the newest points stay), and points closer than kMinStep_m to the previous one
// are not stored at all (a board at rest adds nothing).
#include <QPointF>
#include <QTimer>
#include <QWidget>

#include <vector>

#include "ui/plot/plot_export.hpp"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
QT_END_NAMESPACE
class QLabel;

namespace sins::ui::plot {

class XYTrackPlot : public QWidget, public ExportTarget {
  Q_OBJECT
 public:
  static constexpr std::size_t kCapacity = 20000;
  static constexpr double kMinStep_m = 1e-4;

  XYTrackPlot(const QString& title, const QString& x_title, const QString& y_title,
              QWidget* parent = nullptr);
  ~XYTrackPlot() override;

  void appendPoint(double x_m, double y_m);
  void clear();
  void setPaused(bool paused) { paused_ = paused; }
  void redrawNow();

  int redrawCount() const { return redraw_count_; }
  std::size_t storedPointCount() const { return points_.size(); }
  QPointF currentPoint() const { return points_.empty() ? QPointF() : points_.back(); }
  /// Metres per pixel on each axis after the last redraw (equal when the aspect is kept).
  double metresPerPixelX() const;
  double metresPerPixelY() const;

  bool exportPng(const QString& path, QString* error) override;
  bool exportSvg(const QString& path, QString* error) override;
  bool exportCsv(const QString& path, QString* error) override;

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void onTimer();

  QString title_;
  std::vector<QPointF> points_;
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QValueAxis* axis_x_ = nullptr;
  QValueAxis* axis_y_ = nullptr;
  QLineSeries* track_ = nullptr;
  QScatterSeries* start_ = nullptr;
  QScatterSeries* current_ = nullptr;
  QLabel* readout_ = nullptr;
  QTimer timer_;
  bool dirty_ = false;
  bool paused_ = false;
  int redraw_count_ = 0;
};

}  // namespace sins::ui::plot
