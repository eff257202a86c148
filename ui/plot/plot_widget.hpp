#pragma once
// The base of the painted plots (TimeSeriesPlot, XYTrackPlot): the redraw clock, pause, and the
// export of any plot as PNG (pixels as on screen), SVG (vector) or CSV (the data), with the
// right-click menu. A subclass says how to turn its data into what is drawn (updateData, only
// when data changed) and how to paint it (paintPlot, for the screen and for a vector export).
//
// Redraws cost nothing when nothing changed: tick() does nothing unless new data came in, the
// plot is not paused and it is on screen (a hidden, closed or tabified-away dock draws nothing).
#include <QTimer>
#include <QWidget>

#include "ui/plot/plot_export.hpp"

class QPainter;

namespace sins::ui::plot {

class PlotWidget : public QWidget, public ExportTarget {
  Q_OBJECT
 public:
  explicit PlotWidget(const QString& title, QWidget* parent = nullptr);

  /// Recomputes what is drawn from the data now and schedules one paint.
  void redrawNow();
  /// One frame of the redraw clock: redraws if something changed, the plot is visible and not
  /// paused. The plot's own 30 Hz timer calls it, unless setExternalClock(true): then the owner
  /// (the main window) ticks every plot from one timer, so that all of them repaint in the same
  /// event-loop turn and the window is flushed once per frame, not once per plot.
  void tick();
  void setExternalClock(bool external);
  /// While paused the data keeps coming in; only the drawing stops.
  virtual void setPaused(bool paused);
  bool isPaused() const { return paused_; }
  QString title() const { return title_; }

  // Inspection, for tests and the status line.
  int redrawCount() const { return redraw_count_; }  ///< data updates (redrawNow)
  int paintCount() const { return paint_count_; }    ///< paints on screen
  bool isDirty() const { return dirty_; }

  bool exportPng(const QString& path, QString* error) override;
  bool exportSvg(const QString& path, QString* error) override;

 protected:
  void markDirty() { dirty_ = true; }
  /// Data -> drawable (decimated points, ranges). Called by redrawNow only.
  virtual void updateData() = 0;
  /// Draws the plot into `rect`; `for_export` paints without cached pixmaps (vector output).
  virtual void paintPlot(QPainter& painter, const QRect& rect, bool for_export) = 0;
  /// File name offered by the export dialog.
  virtual QString exportName() const;

  void paintEvent(QPaintEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  QString title_;
  QTimer timer_;
  bool dirty_ = false;
  bool paused_ = false;
  int redraw_count_ = 0;
  int paint_count_ = 0;
};

}  // namespace sins::ui::plot
