#pragma once
// One look for every chart: instrument-like, light background, readable fonts, units on axes.
#include <QString>

QT_BEGIN_NAMESPACE
class QChart;
class QValueAxis;
QT_END_NAMESPACE

namespace sins::ui::plot {

void styleChart(QChart* chart, const QString& title);
void styleAxis(QValueAxis* axis, const QString& title);
/// Small multiples: smaller fonts, tighter margins, no legend.
void styleCompact(QChart* chart, QValueAxis* x, QValueAxis* y, bool compact);

}  // namespace sins::ui::plot
