#include "ui/plot/chart_style.hpp"

#include <QChart>
#include <QLegend>
#include <QValueAxis>

namespace sins::ui::plot {

void styleChart(QChart* chart, const QString& title) {
  chart->setTheme(QChart::ChartThemeLight);
  chart->setTitle(title);
  QFont title_font = chart->titleFont();
  title_font.setPointSizeF(9.5);
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->setMargins(QMargins(4, 2, 4, 2));
  chart->setBackgroundRoundness(0);
  chart->setAnimationOptions(QChart::NoAnimation);  // animations cost CPU at 30 Hz redraws
  chart->legend()->setAlignment(Qt::AlignTop);
  QFont legend_font = chart->legend()->font();
  legend_font.setPointSizeF(8.5);
  chart->legend()->setFont(legend_font);
}

void styleAxis(QValueAxis* axis, const QString& title) {
  axis->setTitleText(title);
  QFont label_font = axis->labelsFont();
  label_font.setPointSizeF(8.0);
  axis->setLabelsFont(label_font);
  QFont title_font = axis->titleFont();
  title_font.setPointSizeF(8.5);
  title_font.setBold(false);
  axis->setTitleFont(title_font);
  axis->setTickCount(6);
  axis->setMinorTickCount(1);
  axis->setLabelFormat(QStringLiteral("%.3g"));
  QPen grid = axis->gridLinePen();
  grid.setColor(QColor(0xd0, 0xd4, 0xda));
  axis->setGridLinePen(grid);
  QPen minor = axis->minorGridLinePen();
  minor.setColor(QColor(0xec, 0xee, 0xf1));
  axis->setMinorGridLinePen(minor);
}

void styleCompact(QChart* chart, QValueAxis* x, QValueAxis* y, bool compact) {
  chart->legend()->setVisible(!compact);
  QFont title_font = chart->titleFont();
  title_font.setPointSizeF(compact ? 8.0 : 9.5);
  chart->setTitleFont(title_font);
  chart->setMargins(compact ? QMargins(0, 0, 2, 0) : QMargins(4, 2, 4, 2));
  for (QValueAxis* axis : {x, y}) {
    QFont label_font = axis->labelsFont();
    label_font.setPointSizeF(compact ? 7.0 : 8.0);
    axis->setLabelsFont(label_font);
    QFont axis_title = axis->titleFont();
    axis_title.setPointSizeF(compact ? 7.0 : 8.5);
    axis->setTitleFont(axis_title);
    axis->setTickCount(compact ? 3 : 6);
    axis->setMinorTickCount(compact ? 0 : 1);
  }
  // Small multiples share the time axis of the plot beside them: no labels, just the grid.
  x->setLabelsVisible(!compact);
  x->setTitleVisible(!compact);
}

}  // namespace sins::ui::plot
