// GUI under load, on the real app path: the main window (ui/main_window.hpp) on a real X
// server, wired to the real FusionWorker on its QThread (ui/worker/worker_thread.hpp) exactly as
// sins-studio does, connected through the connection bar to the simulated device at 2 kHz (IMU)
// + 100 Hz (magnetometer) for N minutes. Reports:
//   - UI frame rate: paints per second of the quaternion plot's drawing surface;
//   - event-loop latency: lateness of a 10 ms precise QTimer probe on the GUI thread, p50/p99/max;
//   - worker CPU: the worker's own figure (its thread CPU time / wall time, sent once a second in
//     LinkStatus), averaged over the run; GUI-thread and whole-process CPU for context (the
//     process figure includes Mesa's render threads);
//   - resident memory (VmRSS) at the start of streaming, after the first minute, and at the end;
//   - the load average at the start and end (the machine is shared);
//   - with --profile, where one frame's time goes (tests/bench_gui/frame_profile.hpp).
// Targets: >= 25 fps, p99 <= 50 ms, worker <= 25 % of a core, RSS flat (<= 10 % growth).
// Prints no verdict and asserts nothing on times: the figures go to docs/performance.md.
//
//   sins_gui_load_bench [--minutes M] [--scenario NAME] [--profile]   (default 0.5 min,
//   chair-circle)
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QStandardPaths>
#include <QThread>
#include <QTimer>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tests/bench_gui/frame_profile.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/connection_bar.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/views/quaternion_dcm_view.hpp"
#include "ui/worker/worker_thread.hpp"

namespace {

double clockS(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double rssMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::stod(line.substr(6)) / 1024.0;  // kB -> MB
  return 0.0;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(k, v.size() - 1)];
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// Counts the paints of a plot's drawing surface: the plot itself or a child covering most of it
// (whatever the plotting backend), i.e. the frames the user actually sees.
class PaintCounter : public QObject {
 public:
  explicit PaintCounter(QWidget* plot) : plot_(plot) {
    plot->installEventFilter(this);
    for (QWidget* child : plot->findChildren<QWidget*>())
      child->installEventFilter(this);
  }
  int count() const { return count_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint) {
      auto* w = static_cast<QWidget*>(watched);
      if (2 * w->width() * w->height() >= plot_->width() * plot_->height())
        ++count_;
    }
    return false;
  }

 private:
  QWidget* plot_;
  int count_ = 0;
};

struct Options {
  double minutes = 0.5;
  std::string scenario = "chair-circle";
  bool profile = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--minutes" && i + 1 < argc) {
      o.minutes = std::atof(argv[++i]);
    } else if (a == "--scenario" && i + 1 < argc) {
      o.scenario = argv[++i];
    } else if (a == "--profile") {
      o.profile = true;
    } else {
      std::fprintf(stderr,
                   "usage: sins_gui_load_bench [--minutes M] [--scenario NAME] [--profile]\n");
      return false;
    }
  }
  if (!(o.minutes > 0.0)) {
    std::fprintf(stderr, "sins_gui_load_bench: --minutes must be positive\n");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt))
    return 1;
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // keep the window layout away from the user's
  QCoreApplication::setOrganizationName(QStringLiteral("SINS Studio Bench"));
  QCoreApplication::setApplicationName(QStringLiteral("sins-gui-load-bench"));

  // As in app/main.cpp: the window, the worker thread attached to it, the default layout.
  sins::ui::MainWindow window;
  sins::ui::WorkerOptions options;
  options.sim_dec_rate = 0;  // ADIS16470 DEC_RATE 0: 2000 samples/s
  sins::ui::WorkerThread worker(options);
  worker.attach(&window);
  window.resetLayout();
  window.resize(1600, 1000);
  window.show();
  auto* scenario = window.connectionBar()->scenarioCombo();
  const int scenario_index = scenario->findText(QString::fromStdString(opt.scenario));
  if (scenario_index < 0) {
    std::fprintf(stderr, "sins_gui_load_bench: unknown scenario \"%s\"\n", opt.scenario.c_str());
    return 1;
  }
  scenario->setCurrentIndex(scenario_index);

  // The worker's own CPU and rate figures, once a second (skipping the first, partial one).
  std::vector<double> worker_cpu, imu_rate;
  long long lost = 0, crc = 0;
  QObject::connect(worker.worker(), &sins::ui::FusionWorker::linkStatus, &window,
                   [&](const sins::ui::LinkStatus& s) {
                     if (s.imu_rate_hz <= 0.0)
                       return;
                     worker_cpu.push_back(s.worker_cpu_percent);
                     imu_rate.push_back(s.imu_rate_hz);
                     lost = s.lost_samples;
                     crc = s.crc_errors;
                   });

  // Event-loop probe: a 10 ms precise timer; its lateness is how long the GUI thread was busy.
  constexpr int kProbeMs = 10;
  std::vector<double> lateness_ms;
  QElapsedTimer probe_clock;
  qint64 last_probe_ns = 0;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(kProbeMs);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = probe_clock.nsecsElapsed();
    if (last_probe_ns != 0)
      lateness_ms.push_back(
          std::max(0.0, 1e-6 * static_cast<double>(now - last_probe_ns) - kProbeMs));
    last_probe_ns = now;
  });

  PaintCounter paints(window.quaternionView()->quaternionPlot());
  const double duration_s = 60.0 * opt.minutes;
  QElapsedTimer wall;
  double rss_start = 0.0, rss_1min = 0.0, rss_max = 0.0;
  double gui_cpu0 = 0.0, proc_cpu0 = 0.0;
  int paints0 = 0;
  std::vector<double> fps_per_s;
  int last_paints = 0;
  std::string load_start;

  // At the end, while the window is still open (quit() closes the windows): the figures, then
  // the frame profile (which must not count in the latency).
  double wall_s = 0.0, gui_cpu_s = 0.0, proc_cpu_s = 0.0, rss_end = 0.0;
  int frames_painted = 0;
  long long frames = 0;
  std::string load_end;
  QTimer sampler;  // once per second: frame rate and memory trace
  const auto finish = [&] {
    probe.stop();
    sampler.stop();
    wall_s = 1e-3 * static_cast<double>(wall.elapsed());
    gui_cpu_s = clockS(CLOCK_THREAD_CPUTIME_ID) - gui_cpu0;
    proc_cpu_s = clockS(CLOCK_PROCESS_CPUTIME_ID) - proc_cpu0;
    rss_end = rssMb();
    frames_painted = paints.count() - paints0;
    frames = window.framesReceived();
    load_end = loadAverage();
    if (opt.profile)
      sins::benchgui::printFrameProfile(window, 20);
  };
  sampler.setInterval(1000);
  QObject::connect(&sampler, &QTimer::timeout, [&] {
    const int r = paints.count();
    fps_per_s.push_back(r - last_paints);
    last_paints = r;
    const double rss = rssMb();
    rss_max = std::max(rss_max, rss);
    if (rss_1min == 0.0 && wall.elapsed() >= 60000)
      rss_1min = rss;
    if (wall.elapsed() >= static_cast<qint64>(1000.0 * duration_s)) {
      finish();
      app.quit();
    }
  });

  // Start once the window is on screen and the event loop runs: press Connect, as a user would.
  QTimer::singleShot(500, [&] {
    load_start = loadAverage();
    rss_start = rssMb();
    rss_max = rss_start;
    gui_cpu0 = clockS(CLOCK_THREAD_CPUTIME_ID);
    proc_cpu0 = clockS(CLOCK_PROCESS_CPUTIME_ID);
    paints0 = last_paints = paints.count();
    window.connectionBar()->connectButton()->click();
    wall.start();
    probe_clock.start();
    probe.start();
    sampler.start();
  });

  app.exec();

  const auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v)
      s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  // Skip the first second (window settling) for the lowest per-second frame rate.
  std::vector<double> steady(fps_per_s.size() > 1 ? fps_per_s.begin() + 1 : fps_per_s.begin(),
                             fps_per_s.end());
  const double rss_ref = rss_1min > 0.0 ? rss_1min : rss_start;
  std::printf(
      "gui load bench: %s, real app path (MainWindow + FusionWorker thread, simulated device "
      "2000 Hz IMU / 100 Hz mag), %.1f s wall\n",
      opt.scenario.c_str(), wall_s);
  std::printf("load_average           %s (start)  %s (end)\n", load_start.c_str(),
              load_end.c_str());
  std::printf("imu_rate_hz            %.0f mean (lost %lld, CRC errors %lld), frames shown %lld\n",
              mean(imu_rate), lost, crc, frames);
  std::printf("ui_fps_mean            %.1f\n", frames_painted / wall_s);
  std::printf("ui_fps_min_1s          %.0f\n",
              steady.empty() ? 0.0 : *std::min_element(steady.begin(), steady.end()));
  std::printf("latency_p50_ms         %.2f\n", percentile(lateness_ms, 0.50));
  std::printf("latency_p99_ms         %.2f\n", percentile(lateness_ms, 0.99));
  std::printf("latency_max_ms         %.2f  (%zu probes)\n", percentile(lateness_ms, 1.0),
              lateness_ms.size());
  std::printf("worker_cpu_percent     %.1f  (max 1 s %.1f)\n", mean(worker_cpu),
              worker_cpu.empty() ? 0.0 : *std::max_element(worker_cpu.begin(), worker_cpu.end()));
  std::printf("gui_thread_cpu_percent %.1f\n", 100.0 * gui_cpu_s / wall_s);
  std::printf("process_cpu_percent    %.1f\n", 100.0 * proc_cpu_s / wall_s);
  std::printf("rss_start_mb           %.1f\n", rss_start);
  if (rss_1min > 0.0)
    std::printf("rss_after_1min_mb      %.1f\n", rss_1min);
  std::printf("rss_end_mb             %.1f  (max %.1f)\n", rss_end, rss_max);
  std::printf("rss_growth_percent     %.1f  (end vs %s)\n", 100.0 * (rss_end - rss_ref) / rss_ref,
              rss_1min > 0.0 ? "after 1 min" : "start");
  // Fails only when nothing streamed (no timing verdict: a loaded machine may show few frames).
  return frames > 0 ? 0 : 1;
}
