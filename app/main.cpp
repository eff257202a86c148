// sins-studio entry point. With --headless it runs a command-line pipeline on a QCoreApplication
// (no display, no widgets platform); otherwise it opens the main window.
#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QPushButton>
#include <QTextStream>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <memory>

#include "app/headless/headless.hpp"
#include "sins/version.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/connection_bar.hpp"
#include "ui/panels/status_panel.hpp"
#include "ui/plot/plot_export.hpp"
#include "ui/worker/worker_thread.hpp"

namespace {

QStringList argumentsOf(int argc, char** argv) {
  QStringList args;
  for (int i = 0; i < argc; ++i)
    args << QString::fromLocal8Bit(argv[i]);
  return args;
}

// Everything after --headless belongs to the headless command.
int indexOfHeadless(const QStringList& args) {
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == QStringLiteral("--headless"))
      return i;
    if (args[i] == QStringLiteral("--"))
      break;
  }
  return -1;
}

void describeOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription(QStringLiteral(
      "Calibrate and monitor an ADIS16470 + RM3100 strapdown inertial navigation system."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({QStringLiteral("headless"),
                    QStringLiteral("Run <command> without a display; see 'commands' below.")});
  parser.addOption({QStringLiteral("screenshot"),
                    QStringLiteral("Connect to the simulated device, run, save a window "
                                   "screenshot to <file> and quit (see --quit-after)."),
                    QStringLiteral("file")});
  parser.addOption({QStringLiteral("quit-after"),
                    QStringLiteral("Quit after <seconds> (with --screenshot: the screenshot is "
                                   "taken then; default 8)."),
                    QStringLiteral("seconds")});
  parser.addOption({QStringLiteral("scenario"),
                    QStringLiteral("Scenario of the simulated device (default: the first)."),
                    QStringLiteral("name")});
  parser.addOption({QStringLiteral("imu-rate"),
                    QStringLiteral("Simulated IMU output rate, Hz: 2000/(DEC_RATE+1), "
                                   "e.g. 2000, 1000, 200 (default 200)."),
                    QStringLiteral("hz")});
  parser.addOption(
      {QStringLiteral("connect"), QStringLiteral("Connect to the simulated device at start.")});
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("sins-studio"));
  QCoreApplication::setOrganizationName(QStringLiteral("SINS Studio"));
  QCoreApplication::setApplicationVersion(QString::fromUtf8(sins::kVersion));

  const QStringList args = argumentsOf(argc, argv);
  const int headless_at = indexOfHeadless(args);
  if (headless_at >= 0) {
    QCoreApplication app(argc, argv);
    QStringList rest = args.mid(headless_at + 1);
    if (rest.isEmpty() || rest.front() == QStringLiteral("--help") ||
        rest.front() == QStringLiteral("-h")) {
      QTextStream(stdout) << "usage: sins-studio --headless <command> [options]\n"
                          << sins::headless::commandsHelp();
      return rest.isEmpty() ? sins::headless::kExitError : sins::headless::kExitOk;
    }
    if (rest.front() == QStringLiteral("--version"))
      rest.front() = QStringLiteral("version");
    return sins::headless::run(rest);
  }

  // Parse before creating the QApplication so --help and --version work with no display.
  QCommandLineParser parser;
  describeOptions(parser);
  if (!parser.parse(args)) {
    QTextStream(stderr) << "sins-studio: " << parser.errorText() << "\n";
    return 1;
  }
  if (parser.isSet(QStringLiteral("version"))) {
    QTextStream(stdout) << sins::kAppName << " " << sins::kVersion << "\n";
    return 0;
  }
  if (parser.isSet(QStringLiteral("help"))) {
    QString help = parser.helpText();
    help.replace(QStringLiteral("<executable_name>"), QStringLiteral("sins-studio"));
    QTextStream(stdout) << help << "\n" << sins::headless::commandsHelp();
    return 0;
  }

  sins::ui::WorkerOptions options;
  if (parser.isSet(QStringLiteral("imu-rate"))) {
    bool ok = false;
    const double hz = parser.value(QStringLiteral("imu-rate")).toDouble(&ok);
    if (!ok || hz <= 0.0 || hz > 2000.0) {
      QTextStream(stderr) << "sins-studio: --imu-rate wants a rate in (0, 2000] Hz\n";
      return 1;
    }
    options.sim_dec_rate = static_cast<std::uint16_t>(std::max(0.0, std::round(2000.0 / hz) - 1.0));
  }
  double quit_after_s = -1.0;
  const QString screenshot = parser.value(QStringLiteral("screenshot"));
  if (parser.isSet(QStringLiteral("quit-after"))) {
    bool ok = false;
    quit_after_s = parser.value(QStringLiteral("quit-after")).toDouble(&ok);
    if (!ok || quit_after_s < 0.0) {
      QTextStream(stderr) << "sins-studio: --quit-after wants a number of seconds\n";
      return 1;
    }
  } else if (!screenshot.isEmpty()) {
    quit_after_s = 8.0;
  }

  QApplication app(argc, argv);
  sins::ui::MainWindow window;
  sins::ui::WorkerThread worker(options);
  worker.attach(&window);
  const bool scripted = !screenshot.isEmpty() || quit_after_s >= 0.0;
  if (scripted)
    window.resetLayout();  // reproducible screenshots, whatever layout the user saved
  window.show();

  sins::ui::LinkStatus last_status;
  QObject::connect(worker.worker(), &sins::ui::FusionWorker::linkStatus, &window,
                   [&last_status](const sins::ui::LinkStatus& s) { last_status = s; });
  if (parser.isSet(QStringLiteral("scenario"))) {
    const QString name = parser.value(QStringLiteral("scenario"));
    auto* combo = window.connectionBar()->scenarioCombo();
    const int index = combo->findText(name);
    if (index < 0) {
      QTextStream(stderr) << "sins-studio: unknown scenario \"" << name << "\"\n";
      return 1;
    }
    combo->setCurrentIndex(index);
  }
  if (!screenshot.isEmpty() || parser.isSet(QStringLiteral("connect")))
    QTimer::singleShot(0, &window, [&window] { window.connectionBar()->connectButton()->click(); });
  if (quit_after_s >= 0.0) {
    QTimer::singleShot(static_cast<int>(quit_after_s * 1000.0), &window, [&] {
      int code = 0;
      QString error;
      if (!screenshot.isEmpty() && !sins::ui::plot::saveWidgetPng(&window, screenshot, &error)) {
        QTextStream(stderr) << "sins-studio: screenshot: " << error << "\n";
        code = 1;
      }
      QTextStream(stdout) << QStringLiteral(
                                 "frames %1, UI redraws %2/s, IMU %3 Hz, worker CPU %4 %\n")
                                 .arg(window.framesReceived())
                                 .arg(window.statusPanel()->uiRate())
                                 .arg(last_status.imu_rate_hz, 0, 'f', 1)
                                 .arg(last_status.worker_cpu_percent, 0, 'f', 1);
      app.exit(code);
    });
  }
  return app.exec();
}
