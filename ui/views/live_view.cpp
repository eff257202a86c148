#include "ui/views/live_view.hpp"

#include "ui/plot/time_series_plot.hpp"

namespace sins::ui {

void LiveView::setTimeWindow(double seconds) {
  for (auto* p : timePlots())
    p->setTimeWindow(seconds);
}

void LiveView::setPaused(bool paused) {
  for (auto* p : timePlots())
    p->setPaused(paused);
}

void LiveView::clear() {
  for (auto* p : timePlots())
    p->clear();
}

}  // namespace sins::ui
