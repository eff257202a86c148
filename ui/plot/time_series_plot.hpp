#pragma once
// A strip chart of named traces against time, painted with QPainter: part of the plotting
// adapter (ui/plot), so the drawing technique stays replaceable behind this API.
//
// Appending is cheap (a copy into a bounded TimeSeriesStore). Drawing happens at most ~30 times
// a second from a clock, only when data changed and the plot is visible and not paused; it draws
// at most four points per pixel column per trace (min/max decimation) over a cached static
// layer (axes, grid, labels: re-rendered only when the size or an axis range changes).
#include <QColor>
#include <QString>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "ui/plot/plot_frame.hpp"
#include "ui/plot/plot_widget.hpp"
#include "ui/plot/time_series_store.hpp"

namespace sins::ui::plot {

class TimeSeriesPlot : public PlotWidget {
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
  void setPaused(bool paused) override;
  /// Fixed y range, or automatic (default) with at least `min_span` of height.
  void setYRange(double lo, double hi);
  void setAutoYRange(double min_span);
  void setReadoutDecimals(int decimals) { readout_decimals_ = decimals; }
  void setReadoutVisible(bool visible);
  /// The legend is the readout line (a colour mark and the name of each trace); without the
  /// readout it shows the names alone.
  void setLegendVisible(bool visible);
  /// Compact form for small multiples (the DCM grid): small fonts, no time labels.
  void setCompact(bool compact);

  // Inspection, for tests and the status line.
  int traceCount() const { return static_cast<int>(traces_.size()); }
  std::optional<double> plottedLastValue(int trace) const;
  int plottedPointCount(int trace) const;
  /// The decimated points last computed for drawing (time, value).
  const std::vector<PlotPoint>& plottedPoints(int trace) const;
  int spanCount(int category) const;
  const TimeSeriesStore* store() const { return store_.get(); }
  const PlotFrame& frame() const { return frame_; }
  /// The text of the readout line (names, values and unit), as drawn.
  QString readoutText() const;
  /// Lines the readout took in the last paint (it wraps in narrow docks instead of being cut).
  int readoutLineCount() const { return readout_lines_; }

  /// The full-rate samples of the current window (up to the full-rate capacity).
  bool exportCsv(const QString& path, QString* error) override;

 protected:
  void updateData() override;
  void paintPlot(QPainter& painter, const QRect& rect, bool for_export) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Trace {
    QString name;
    QColor colour;
    std::vector<PlotPoint> points;  // decimated, in data units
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
    std::vector<Span> drawn;  // merged to pixel resolution and clipped to the window
  };
  static constexpr std::size_t kMaxSpans = 4096;

  void ensureStore();
  void updateTimeRange(double& x0, double& x1) const;
  void updateSpans(double x0, double x1, int columns);
  /// Lays out the readout items into lines that fit `width`; returns the height taken.
  int layoutReadout(int width);
  void paintReadout(QPainter& painter, const QRect& rect) const;

  QString title_;
  QString unit_;
  TimeSeriesStoreCapacity capacity_;
  std::unique_ptr<TimeSeriesStore> store_;
  std::vector<Trace> traces_;
  std::vector<SpanCategory> span_categories_;
  PlotFrame frame_;
  double window_s_ = 10.0;
  bool auto_y_ = true;
  double min_y_span_ = 1e-3;
  double y_lo_ = -1.0, y_hi_ = 1.0;
  int readout_decimals_ = 3;
  bool readout_visible_ = true;
  bool legend_visible_ = true;
  bool compact_ = false;
  int columns_ = 600;  // plot-area width of the last paint: the decimation's pixel columns
  struct ReadoutItem {
    QColor colour;
    QString text;
    QPoint at;  // laid out by layoutReadout
  };
  std::vector<ReadoutItem> readout_;
  int readout_height_ = 0;
  int readout_width_ = -1;
  int readout_lines_ = 0;
  std::vector<float> row_scratch_;
};

}  // namespace sins::ui::plot
