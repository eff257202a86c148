// GUI under load: the main window (ui/main_window.hpp) on a real X server, fed by the simulated
// device at 2 kHz (IMU) + 100 Hz (magnetometer) through the per-sample pipeline on a worker
// QThread, for N minutes. Reports:
//   - UI frame rate: redraws per second of the quaternion plot (the status bar's "UI rate");
//   - event-loop latency: lateness of a 10 ms precise QTimer probe on the GUI thread, p50/p99/max;
//   - worker CPU: the worker thread's CPU time / wall time (% of one core), and GUI-thread CPU
//     (split: taking in the batches / the rest) and whole-process CPU for context (the process
//     figure includes Mesa's render threads);
//   - resident memory (VmRSS) at the start of streaming, after the first minute, and at the end.
// Targets: >= 25 fps, p99 <= 50 ms, worker <= 25 % of a core, RSS flat (<= 10 % growth).
// Prints no verdict and asserts nothing on times: the figures go to docs/performance.md.
//
//   sins_gui_load_bench [--minutes M] [--scenario NAME]    (default 0.5 min, chair-circle)
#include <QApplication>
#include <QElapsedTimer>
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

#include "tests/bench_gui/bench_worker.hpp"
#include "ui/main_window.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/views/quaternion_dcm_view.hpp"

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

struct Options {
  double minutes = 0.5;
  std::string scenario = "chair-circle";
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--minutes" && i + 1 < argc) {
      o.minutes = std::atof(argv[++i]);
    } else if (a == "--scenario" && i + 1 < argc) {
      o.scenario = argv[++i];
    } else {
      std::fprintf(stderr, "usage: sins_gui_load_bench [--minutes M] [--scenario NAME]\n");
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
  qRegisterMetaType<sins::ui::FusionBatch>();
  sins::io::registerIoMetaTypes();

  sins::ui::MainWindow window;
  window.resize(1600, 1000);
  window.show();

  sins::io::SimulatedSourceSettings settings;
  settings.device.scenario = sins::sim::scenarioDefaults(opt.scenario);
  settings.device.scenario.laps = 0.0;  // keep moving (chair-circle)
  settings.device.device.dec_rate = 0;  // 2000 SPS
  settings.device.device.mag.rate_hz = 100.0;
  settings.device.loop = true;
  settings.speed = 1.0;

  QThread worker_thread;
  worker_thread.setObjectName(QStringLiteral("bench-worker"));
  auto* worker = new sins::benchgui::BenchWorker(settings);
  worker->moveToThread(&worker_thread);
  QObject::connect(&worker_thread, &QThread::finished, worker, &QObject::deleteLater);
  // Batches reach the window by queued connection, as from the real worker; the GUI-thread CPU
  // spent taking them in is timed apart from the rest (mostly redraws).
  double ingest_cpu_s = 0.0;
  QObject::connect(
      worker, &sins::benchgui::BenchWorker::fusionBatch, &window,
      [&](const sins::ui::FusionBatch& batch) {
        const double c0 = clockS(CLOCK_THREAD_CPUTIME_ID);
        window.onFusionBatch(batch);
        ingest_cpu_s += clockS(CLOCK_THREAD_CPUTIME_ID) - c0;
      },
      Qt::QueuedConnection);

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

  auto* plot = window.quaternionView()->quaternionPlot();
  const double duration_s = 60.0 * opt.minutes;
  QElapsedTimer wall;
  double rss_start = 0.0, rss_1min = 0.0, rss_max = 0.0;
  double gui_cpu0 = 0.0, proc_cpu0 = 0.0;
  int redraws0 = 0;
  std::vector<double> fps_per_s;
  int last_redraws = 0;

  QTimer sampler;  // once per second: frame rate and memory trace
  sampler.setInterval(1000);
  QObject::connect(&sampler, &QTimer::timeout, [&] {
    const int r = plot->redrawCount();
    fps_per_s.push_back(r - last_redraws);
    last_redraws = r;
    const double rss = rssMb();
    rss_max = std::max(rss_max, rss);
    if (rss_1min == 0.0 && wall.elapsed() >= 60000)
      rss_1min = rss;
    if (wall.elapsed() >= static_cast<qint64>(1000.0 * duration_s))
      app.quit();
  });

  // Start once the window is on screen and the event loop runs.
  QTimer::singleShot(500, [&] {
    rss_start = rssMb();
    rss_max = rss_start;
    gui_cpu0 = clockS(CLOCK_THREAD_CPUTIME_ID);
    proc_cpu0 = clockS(CLOCK_PROCESS_CPUTIME_ID);
    redraws0 = last_redraws = plot->redrawCount();
    worker_thread.start();
    QMetaObject::invokeMethod(worker, &sins::benchgui::BenchWorker::start, Qt::QueuedConnection);
    wall.start();
    probe_clock.start();
    probe.start();
    sampler.start();
  });

  app.exec();

  const double wall_s = 1e-3 * static_cast<double>(wall.elapsed());
  const double worker_cpu_s = worker->threadCpuS();
  const double gui_cpu_s = clockS(CLOCK_THREAD_CPUTIME_ID) - gui_cpu0;
  const double proc_cpu_s = clockS(CLOCK_PROCESS_CPUTIME_ID) - proc_cpu0;
  const double rss_end = rssMb();
  const int redraws = plot->redrawCount() - redraws0;
  const long long samples = worker->imuSamples();
  const long long frames = window.framesReceived();
  probe.stop();
  sampler.stop();
  QMetaObject::invokeMethod(worker, &sins::benchgui::BenchWorker::stop,
                            Qt::BlockingQueuedConnection);
  worker_thread.quit();
  worker_thread.wait();

  // Skip the first second (window settling) for the lowest per-second frame rate.
  std::vector<double> steady(fps_per_s.size() > 1 ? fps_per_s.begin() + 1 : fps_per_s.begin(),
                             fps_per_s.end());
  const double rss_ref = rss_1min > 0.0 ? rss_1min : rss_start;
  std::printf(
      "gui load bench: %s at 2000 Hz IMU / 100 Hz mag, %.1f s wall (stand-in worker: "
      "SimulatedDeviceSource + FusionPipeline on a QThread)\n",
      opt.scenario.c_str(), wall_s);
  std::printf("imu_samples            %lld (%.0f /s), frames shown in window %lld\n", samples,
              samples / wall_s, frames);
  std::printf("ui_fps_mean            %.1f\n", redraws / wall_s);
  std::printf("ui_fps_min_1s          %.0f\n",
              steady.empty() ? 0.0 : *std::min_element(steady.begin(), steady.end()));
  std::printf("latency_p50_ms         %.2f\n", percentile(lateness_ms, 0.50));
  std::printf("latency_p99_ms         %.2f\n", percentile(lateness_ms, 0.99));
  std::printf("latency_max_ms         %.2f  (%zu probes)\n", percentile(lateness_ms, 1.0),
              lateness_ms.size());
  std::printf("worker_cpu_percent     %.1f\n", 100.0 * worker_cpu_s / wall_s);
  std::printf("gui_thread_cpu_percent %.1f\n", 100.0 * gui_cpu_s / wall_s);
  std::printf("gui_ingest_cpu_percent %.1f  (onFusionBatch; the rest is mostly redraws)\n",
              100.0 * ingest_cpu_s / wall_s);
  std::printf("process_cpu_percent    %.1f\n", 100.0 * proc_cpu_s / wall_s);
  std::printf("rss_start_mb           %.1f\n", rss_start);
  if (rss_1min > 0.0)
    std::printf("rss_after_1min_mb      %.1f\n", rss_1min);
  std::printf("rss_end_mb             %.1f  (max %.1f)\n", rss_end, rss_max);
  std::printf("rss_growth_percent     %.1f  (end vs %s)\n", 100.0 * (rss_end - rss_ref) / rss_ref,
              rss_1min > 0.0 ? "after 1 min" : "start");
  // Fails only when nothing streamed (no timing verdict: a loaded machine may show few redraws).
  return samples > 0 ? 0 : 1;
}
