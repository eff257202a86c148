#pragma once
// The static layer of a painted plot: background, title, plot-area frame, grid, tick labels and
// axis titles. It is rendered into a cached pixmap and re-rendered only when the size, the axis
// ranges or the texts change; a frame then costs one pixmap copy plus the data on top.
#include <QFont>
#include <QPixmap>
#include <QRect>
#include <QString>

#include "ui/plot/axis_ticks.hpp"

class QPainter;

namespace sins::ui::plot {

class PlotFrame {
 public:
  void setTitle(const QString& title);
  void setAxisTitles(const QString& x_title, const QString& y_title);
  /// Small multiples: smaller fonts, no x labels or axis titles, fewer ticks.
  void setCompact(bool compact);
  bool compact() const { return compact_; }
  int targetTickCount() const { return compact_ ? 4 : 6; }
  void setXTicks(const AxisTicks& ticks);
  void setYTicks(const AxisTicks& ticks);
  const AxisTicks& xTicks() const { return x_; }
  const AxisTicks& yTicks() const { return y_; }

  QFont titleFont() const;
  QFont labelFont() const;
  /// Height of the title line: the caller's text (readouts) goes right below it.
  int titleHeight() const;
  /// The data area inside `rect` when `top_px` pixels below the title are taken by the caller.
  QRectF plotArea(const QRect& rect, int top_px) const;
  /// Draws the static layer; from the cache unless `use_cache` is false (vector export).
  void paint(QPainter& painter, const QRect& rect, int top_px, bool use_cache);
  /// Data coordinates to pixels in `area`.
  QPointF map(const QRectF& area, double x, double y) const;
  int cacheRenders() const { return cache_renders_; }

 private:
  void render(QPainter& painter, const QRect& rect, int top_px) const;

  QString title_, x_title_, y_title_;
  bool compact_ = false;
  AxisTicks x_, y_;
  QPixmap cache_;
  bool cache_valid_ = false;
  QSize cache_size_;
  int cache_top_ = -1;
  int cache_renders_ = 0;
};

}  // namespace sins::ui::plot
