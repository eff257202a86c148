#include "ui/plot/plot_widget.hpp"

#include <QContextMenuEvent>
#include <QMenu>
#include <QPainter>

namespace sins::ui::plot {

PlotWidget::PlotWidget(const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  setAttribute(Qt::WA_OpaquePaintEvent);  // the static layer covers every pixel
  timer_.setInterval(33);                 // ~30 Hz: faster is invisible, slower looks jerky
  connect(&timer_, &QTimer::timeout, this, &PlotWidget::tick);
  timer_.start();
}

void PlotWidget::redrawNow() {
  dirty_ = false;
  ++redraw_count_;
  updateData();
  update();
}

void PlotWidget::tick() {
  if (dirty_ && !paused_ && isVisible() && !visibleRegion().isEmpty())
    redrawNow();
}

void PlotWidget::setExternalClock(bool external) {
  if (external)
    timer_.stop();
  else
    timer_.start();
}

void PlotWidget::setPaused(bool paused) {
  paused_ = paused;
  dirty_ = true;
  if (paused)
    redrawNow();  // once, to show "(paused)"
}

QString PlotWidget::exportName() const {
  return title_.simplified().replace(QLatin1Char(' '), QLatin1Char('_')) + QStringLiteral(".png");
}

void PlotWidget::paintEvent(QPaintEvent*) {
  ++paint_count_;
  QPainter painter(this);
  paintPlot(painter, rect(), false);
}

bool PlotWidget::exportPng(const QString& path, QString* error) {
  updateData();
  return saveWidgetPng(this, path, error);
}

bool PlotWidget::exportSvg(const QString& path, QString* error) {
  updateData();
  return savePaintedSvg(
      size(), path, title_, [this](QPainter& p) { paintPlot(p, rect(), true); }, error);
}

void PlotWidget::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* pause = menu.addAction(paused_ ? tr("Resume plotting") : tr("Pause plotting"));
  QAction* exporter = menu.addAction(tr("Export as PNG / SVG / CSV…"));
  QAction* chosen = menu.exec(event->globalPos());
  if (chosen == pause)
    setPaused(!paused_);
  else if (chosen == exporter)
    runExportDialog(this, *this, exportName());
}

}  // namespace sins::ui::plot
