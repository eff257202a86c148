#pragma once
// Top view of a track (X-Y in metres) with start and current markers and a scale bar, drawn at
// equal scale on both axes so distances and angles look true. Part of the plotting adapter
// (painted with QPainter, like TimeSeriesPlot).
//
// Memory is bounded: at most kCapacity points are kept; when full, every other point is dropped
// (the start and the newest points stay), and points closer than kMinStep_m to the previous one
// are not stored at all (a board at rest adds nothing). Drawing skips points that fall on the
// pixel of the previous one.
#include <QPointF>

#include <vector>

#include "ui/plot/plot_frame.hpp"
#include "ui/plot/plot_widget.hpp"

namespace sins::ui::plot {

class XYTrackPlot : public PlotWidget {
  Q_OBJECT
 public:
  static constexpr std::size_t kCapacity = 20000;
  static constexpr double kMinStep_m = 1e-4;

  XYTrackPlot(const QString& title, const QString& x_title, const QString& y_title,
              QWidget* parent = nullptr);
  ~XYTrackPlot() override;

  void appendPoint(double x_m, double y_m);
  void clear();

  std::size_t storedPointCount() const { return points_.size(); }
  QPointF currentPoint() const { return points_.empty() ? QPointF() : points_.back(); }
  /// Metres per pixel on each axis after the last paint (equal: the aspect is kept).
  double metresPerPixelX() const;
  double metresPerPixelY() const;
  /// Length of the scale bar of the last paint, metres (a clean number).
  double scaleBarMetres() const { return scale_bar_m_; }
  /// Points drawn by the last paint (after skipping those on the same pixel).
  int drawnPointCount() const { return drawn_points_; }

  bool exportCsv(const QString& path, QString* error) override;

 protected:
  void updateData() override;
  void paintPlot(QPainter& painter, const QRect& rect, bool for_export) override;
  QString exportName() const override { return QStringLiteral("track.png"); }
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Axis ranges with the same metres per pixel on both axes for the plot area of `rect`.
  QRectF fitRanges(const QRect& rect);
  int readoutHeight(int width) const;

  std::vector<QPointF> points_;
  double x_lo_ = -0.5, x_hi_ = 0.5, y_lo_ = -0.5, y_hi_ = 0.5;  // data bounds
  PlotFrame frame_;
  QString readout_;
  QRectF area_;  // plot area of the last paint
  double scale_bar_m_ = 0.0;
  int drawn_points_ = 0;
};

}  // namespace sins::ui::plot
