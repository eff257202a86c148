#pragma once
// A strip chart of named traces against time: the plotting adapter (the only code, with
// xy_track_plot, that talks to Qt Charts, so that choice stays replaceable).
//
// Appending is cheap (a copy into a bounded TimeSeriesStore); drawing happens at most ~30 times a
// second from a timer, only when something changed and the plot is visible, and draws at most
// four points per pixel column per trace (min/max decimation).
#include <QColor>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "ui/plot/plot_export.hpp"
#include "ui/plot/time_series_store.hpp"

class QLabel;
QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QAreaSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace sins::ui::plot {

class TimeSeriesPlot : public QWidget, public ExportTarget {
  Q_OBJECT
 public:
  /// `y_title` carries the unit, e.g. "a [m/s²]"; `unit` is appended to the live readout.
  TimeSeriesPlot(const QString& title, const QString& y_title, const QString& unit,
                 QWidget* parent = nullptr, TimeSeriesStoreCapacity capacity = {});
  ~TimeSeriesPlot() override;

  /// Traces and span categories are declared before the first sample.
  int addTrace(const QString& name, const QColor& colour);
  /// A shaded band drawn where the category is active, between `band_lo` and `band_hi` of the
  /// plot height (0 = bottom, 1 = top).
  int addSpanCategory(const QString& name, const QColor& colour, double band_lo = 0.0,
                      double band_hi = 1.0);

  /// One sample of every trace (values has traceCount() entries).
  void appendRow(double t_s, const float* values);
  void appendRow(double t_s, std::initializer_list<float> values);
  /// Opens or extends (active) or closes (inactive) the category's span at time t_s.
  void setSpanActive(int category, double t_s, bool active);
  void clear();

  /// Seconds of the newest data shown; 0 shows the whole session.
  void setTimeWindow(double seconds);
  double timeWindow() const { return window_s_; }
  /// While paused the data keeps coming into the buffers; only the drawing stops.
  void setPaused(bool paused);
  bool isPaused() const { return paused_; }
  /// Fixed y range, or automatic (default) with at least `min_span` of height.
  void setYRange(double lo, double hi);
  void setAutoYRange(double min_span);
  void setReadoutDecimals(int decimals) { readout_decimals_ = decimals; }
  void setReadoutVisible(bool visible);
  void setLegendVisible(bool visible);
  /// Compact form for small multiples (the DCM grid): small fonts, no legend.
  void setCompact(bool compact);

  /// Draws now (the timer calls this when data changed).
  void redrawNow();

  // Inspection, for tests and the status line.
  int traceCount() const { return static_cast<int>(traces_.size()); }
  int redrawCount() const { return redraw_count_; }
  std::optional<double> plottedLastValue(int trace) const;
  int plottedPointCount(int trace) const;
  int spanCount(int category) const;
  const TimeSeriesStore* store() const { return store_.get(); }
  QString title() const { return title_; }

  bool exportPng(const QString& path, QString* error) override;
  bool exportSvg(const QString& path, QString* error) override;
  /// The full-rate samples of the current window (up to the full-rate capacity).
  bool exportCsv(const QString& path, QString* error) override;

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  struct Trace {
    QString name;
    QColor colour;
    QLineSeries* series = nullptr;
  };
  struct Span {
    double begin = 0.0;
    double end = 0.0;
  };
  struct SpanCategory {
    QString name;
    QColor colour;
    double band_lo = 0.0, band_hi = 1.0;
    std::deque<Span> spans;  // at most kMaxSpans, oldest dropped
    bool open = false;
    QAreaSeries* area = nullptr;
    QLineSeries* upper = nullptr;
    QLineSeries* lower = nullptr;
  };
  static constexpr std::size_t kMaxSpans = 4096;

  void onTimer();
  void ensureStore();
  void updateSpans(double x0, double x1, int columns);
  void updateReadout();

  QString title_;
  QString unit_;
  TimeSeriesStoreCapacity capacity_;
  std::unique_ptr<TimeSeriesStore> store_;
  std::vector<Trace> traces_;
  std::vector<SpanCategory> span_categories_;
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QValueAxis* axis_t_ = nullptr;
  QValueAxis* axis_y_ = nullptr;
  QValueAxis* axis_band_ = nullptr;
  QLabel* readout_ = nullptr;
  QTimer timer_;
  double window_s_ = 10.0;
  bool paused_ = false;
  bool dirty_ = false;
  bool auto_y_ = true;
  double min_y_span_ = 1e-3;
  int readout_decimals_ = 3;
  int redraw_count_ = 0;
  bool compact_ = false;
  std::vector<float> row_scratch_;
};

}  // namespace sins::ui::plot
