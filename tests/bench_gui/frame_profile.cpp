#include "tests/bench_gui/frame_profile.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QWidget>

#include <time.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "ui/gl/attitude_gl_view.hpp"
#include "ui/main_window.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/plot/xy_track_plot.hpp"
#include "ui/views/attitude_view.hpp"
#include "ui/views/gate_timeline_view.hpp"
#include "ui/views/nav_kinematics_view.hpp"
#include "ui/views/quaternion_dcm_view.hpp"
#include "ui/views/track_view.hpp"

namespace sins::benchgui {
namespace {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Item {
  std::string name;
  std::function<void()> step;  // marks something dirty; the event loop then paints and flushes
};

// Every paint and flush pending at the start is done first, so that an item pays only for
// itself.
void settle() {
  QCoreApplication::processEvents();
}

}  // namespace

void printFrameProfile(ui::MainWindow& window, int rounds) {
  using ui::plot::TimeSeriesPlot;
  std::vector<Item> items;
  const auto plot = [&items](const char* name, TimeSeriesPlot* p) {
    if (p->isVisible())
      items.push_back({name, [p] { p->redrawNow(); }});
  };
  plot("quaternion (4 traces)", window.quaternionView()->quaternionPlot());
  for (int k = 0; k < 9; ++k)
    plot(k == 0 ? "DCM cell C11 (1 trace, compact)" : "DCM cell",
         window.quaternionView()->dcmPlot(k / 3, k % 3));
  plot("Euler angles (3 traces)", window.attitudeView()->anglesPlot());
  plot("acceleration (6 traces + ZUPT)", window.kinematicsView()->accelerationPlot());
  plot("velocity (3 traces + ZUPT)", window.kinematicsView()->velocityPlot());
  plot("position (3 traces)", window.trackView()->positionPlot());
  plot("gate timeline (16 span lanes)", window.gateView()->timelinePlot());
  if (auto* top = window.trackView()->topView(); top->isVisible())
    items.push_back({"track top view", [top] { top->redrawNow(); }});
  if (auto* gl = window.attitudeView()->glView(); gl->isVisible())
    items.push_back({"3-D attitude view", [gl] { gl->update(); }});
  items.push_back(
      {"one-pixel flush (composition alone)", [&window] { window.update(0, 0, 1, 1); }});
  items.push_back({"whole window repaint", [&window] { window.update(); }});

  std::printf(
      "frame profile (%d rounds, per item: update + paint + flush; wall / GUI-thread CPU):\n",
      rounds);
  double dcm_wall = 0.0, dcm_cpu = 0.0;
  double sum_wall = 0.0, sum_cpu = 0.0;
  for (const Item& item : items) {
    settle();
    QElapsedTimer wall;
    wall.start();
    const double cpu0 = threadCpuMs();
    for (int r = 0; r < rounds; ++r) {
      item.step();
      QCoreApplication::processEvents();
    }
    const double w = 1e-6 * static_cast<double>(wall.nsecsElapsed()) / rounds;
    const double c = (threadCpuMs() - cpu0) / rounds;
    if (item.name.rfind("DCM", 0) == 0) {
      dcm_wall += w;
      dcm_cpu += c;
    }
    if (item.name.rfind("DCM cell", 0) != 0 || item.name == "DCM cell C11 (1 trace, compact)")
      std::printf("  %-40s %7.2f ms wall %7.2f ms cpu\n", item.name.c_str(), w, c);
    if (item.name.rfind("one-pixel", 0) != 0 && item.name.rfind("whole", 0) != 0) {
      sum_wall += w;
      sum_cpu += c;
    }
  }
  std::printf("  %-40s %7.2f ms wall %7.2f ms cpu\n", "DCM grid, all 9 cells", dcm_wall, dcm_cpu);
  std::printf("  %-40s %7.2f ms wall %7.2f ms cpu\n", "sum of the items, each flushed apart",
              sum_wall, sum_cpu);
}

}  // namespace sins::benchgui
