#pragma once
// A small log-log plot drawn with QPainter (Allan deviation curves): decade grid with labels,
// curves with an optional shaded confidence band, and dashed reference lines (fitted slopes).
#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace sins::ui {

struct LogLogCurve {
  QString name;
  QColor colour;
  std::vector<double> x, y;           ///< positive values; others are skipped
  std::vector<double> y_low, y_high;  ///< confidence band (empty: none)
  bool dashed = false;                ///< reference line (fitted slope), no legend entry
};

class LogLogPlot : public QWidget {
  Q_OBJECT
 public:
  explicit LogLogPlot(QWidget* parent = nullptr);
  void setTitle(const QString& title);
  void setAxisLabels(const QString& x_label, const QString& y_label);
  void setCurves(std::vector<LogLogCurve> curves);
  const std::vector<LogLogCurve>& curves() const { return curves_; }
  QSize sizeHint() const override { return {520, 360}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString title_, x_label_, y_label_;
  std::vector<LogLogCurve> curves_;
};

}  // namespace sins::ui
